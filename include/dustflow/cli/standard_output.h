#pragma once
// Standard output as an output (docs/reliability.md): the CLI writes std::cout through this
// buffer straight to file descriptor 1, so that a write that fails (a full disk, a closed
// pipe) is known with its cause when the command ends.
#include <streambuf>
#include <string>
#include <vector>

namespace dustflow {

/// Installed as std::cout's buffer while it lives; the previous buffer is restored after it.
class StandardOutputBuffer : public std::streambuf {
 public:
  StandardOutputBuffer();
  ~StandardOutputBuffer() override;
  StandardOutputBuffer(const StandardOutputBuffer&) = delete;
  StandardOutputBuffer& operator=(const StandardOutputBuffer&) = delete;
  /// The errno of the first write to descriptor 1 that failed, or 0.
  int error() const { return error_; }
  /// "" when every byte was written, else "cannot write to standard output: <cause>".
  std::string failure();

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  bool drain();
  std::vector<char> buffer_;
  int error_ = 0;
  std::streambuf* previous_ = nullptr;
};

}  // namespace dustflow
