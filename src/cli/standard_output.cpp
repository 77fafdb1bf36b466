// Standard output as an output (include/dustflow/cli/standard_output.h).
#include "dustflow/cli/standard_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

namespace dustflow {

StandardOutputBuffer::StandardOutputBuffer() : buffer_(1u << 16) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  previous_ = std::cout.rdbuf(this);
}

StandardOutputBuffer::~StandardOutputBuffer() {
  drain();
  std::cout.rdbuf(previous_);
}

/// Writes the buffered bytes to descriptor 1 (after a failure they are dropped: the output is
/// lost either way, and the first cause is kept).
bool StandardOutputBuffer::drain() {
  const char* p = pbase();
  while (error_ == 0 && p < pptr()) {
    const ssize_t n = ::write(1, p, static_cast<std::size_t>(pptr() - p));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = n < 0 ? errno : EIO;
      break;
    }
    p += n;
  }
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return error_ == 0;
}

StandardOutputBuffer::int_type StandardOutputBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int StandardOutputBuffer::sync() { return drain() ? 0 : -1; }

std::string StandardOutputBuffer::failure() {
  drain();
  if (error_ == 0) return "";
  return std::string("cannot write to standard output: ") + std::strerror(error_);
}

}  // namespace dustflow
