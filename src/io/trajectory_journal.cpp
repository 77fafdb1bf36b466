#include "dustflow/io/trajectory_journal.h"

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "dustflow/core/fnv1a.h"
#include "dustflow/core/input_error.h"
#include "dustflow/core/input_file.h"

namespace dustflow {
namespace {

// Header: the magic, the stamp's FNV-1a hash, its length [bytes] and its text.
constexpr char kHeaderMagic[12] = {'D', 'F', 'J', 'O', 'U', 'R', 'N', 'A', 'L', '0', '6', '\n'};
constexpr char kFormerMagic[10] = {'D', 'F', 'J', 'O', 'U', 'R', 'N', 'A', 'L', '0'};
constexpr std::uint32_t kRecordMagic = 0x4C4E524A;  // "JRNL"
constexpr std::uint64_t kMaxStampBytes = 1ull << 26;

/// Serialisation buffer: POD values appended in native byte order.
class Buffer {
 public:
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    data_.insert(data_.end(), p, p + sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    data_.insert(data_.end(), s.begin(), s.end());
  }
  const std::vector<char>& data() const { return data_; }

 private:
  std::vector<char> data_;
};

class Reader {
 public:
  Reader(const char* p, std::size_t n) : p_(p), end_(p + n) {}
  template <typename T>
  T get() {
    if (p_ + sizeof(T) > end_) throw std::runtime_error("journal record too short");
    T v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    if (p_ + n > end_) throw std::runtime_error("journal record too short");
    std::string s(p_, n);
    p_ += n;
    return s;
  }

 private:
  const char* p_;
  const char* end_;
};

std::uint64_t fnvBytes(const char* p, std::size_t n) { return fnv1a64Update(kFnv1a64Basis, p, n); }

Buffer serialise(const Trajectory& t) {
  Buffer b;
  b.put(t.id);
  b.put(t.variant);
  b.putString(t.label);
  b.put(t.radius_um);
  b.put(t.density_kg_m3);
  b.put(t.q_star);
  b.put(t.beta0);
  b.put(static_cast<int>(t.field_weighting));
  b.put(t.temperature_species_radius_um);
  b.put(t.y0);
  b.put<std::uint64_t>(t.samples.size());
  for (const Sample& s : t.samples) {
    b.put(s.t);
    b.put(s.y);
    b.put(s.tau);
    b.put(s.stokes);
    b.put(s.temperature_k);
    b.put(static_cast<int>(s.method));
  }
  b.put<std::uint64_t>(t.events.size());
  for (const Event& e : t.events) {
    b.put(e.t);
    b.put(e.y);
    b.put(e.kind);
    b.put(e.direction);
    b.put(e.tau_level);
  }
  b.put(static_cast<int>(t.status));
  b.putString(t.message);
  b.put(t.t_end);
  b.put(t.counters);
  b.put<std::uint64_t>(t.residence.above_temperature.size());
  for (double v : t.residence.above_temperature) b.put(v);
  b.put(t.residence.exposed);
  return b;
}

Trajectory deserialise(const char* p, std::size_t n) {
  Reader r(p, n);
  Trajectory t;
  t.id = r.get<int>();
  t.variant = r.get<int>();
  t.label = r.getString();
  t.radius_um = r.get<double>();
  t.density_kg_m3 = r.get<double>();
  t.q_star = r.get<double>();
  t.beta0 = r.get<double>();
  t.field_weighting = static_cast<FieldWeighting>(r.get<int>());
  t.temperature_species_radius_um = r.get<double>();
  t.y0 = r.get<State6>();
  t.samples.resize(r.get<std::uint64_t>());
  for (Sample& s : t.samples) {
    s.t = r.get<double>();
    s.y = r.get<State6>();
    s.tau = r.get<double>();
    s.stokes = r.get<double>();
    s.temperature_k = r.get<double>();
    s.method = static_cast<Method>(r.get<int>());
  }
  t.events.resize(r.get<std::uint64_t>());
  for (Event& e : t.events) {
    e.t = r.get<double>();
    e.y = r.get<State6>();
    e.kind = r.get<int>();
    e.direction = r.get<int>();
    e.tau_level = r.get<double>();
  }
  t.status = static_cast<GrainStatus>(r.get<int>());
  t.message = r.getString();
  t.t_end = r.get<double>();
  t.counters = r.get<SolverCounters>();
  t.residence.above_temperature.resize(r.get<std::uint64_t>());
  for (double& v : t.residence.above_temperature) v = r.get<double>();
  t.residence.exposed = r.get<double>();
  return t;
}

[[noreturn]] void ioError(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}


/// Reads the header of the journal open as `f` and throws InputError naming `path` unless it
/// holds `stamp`.
void checkStamp(std::FILE* f, const std::string& path, const std::string& stamp) {
  char magic[sizeof(kHeaderMagic)];
  std::uint64_t hash = 0, length = 0;
  const bool read = std::fread(magic, sizeof(magic), 1, f) == 1;
  if (read && std::memcmp(magic, kFormerMagic, sizeof(kFormerMagic)) == 0 &&
      std::memcmp(magic, kHeaderMagic, sizeof(magic)) != 0)
    throw InputError(path + ": a journal of an earlier dustflow version, which recorded no "
                            "digest of the input files; finish it with that version, or remove it");
  if (!read || std::memcmp(magic, kHeaderMagic, sizeof(magic)) != 0 ||
      std::fread(&hash, sizeof(hash), 1, f) != 1 || std::fread(&length, sizeof(length), 1, f) != 1 ||
      length > kMaxStampBytes)
    throw InputError(path + ": not a dustflow run journal");
  std::string was(static_cast<std::size_t>(length), '\0');
  if (std::fread(was.data(), 1, was.size(), f) != was.size() || fnv1a64(was) != hash)
    throw InputError(path + ": not a dustflow run journal (its header is damaged)");
  if (was != recordedStamp(stamp))
    throw InputError(path + ": the journal continues a different run: " +
                     stampDifference(was, stamp) +
                     "; resume with the same configuration, --set options and input files, or "
                     "remove the journal");
}

}  // namespace

std::uint64_t fnv1a64(const std::string& text) { return fnvBytes(text.data(), text.size()); }

JournalWriter::JournalWriter(const std::string& path, const std::string& stamp, bool append,
                             std::uint64_t valid_bytes)
    : path_(path) {
  if (append) {
    if (::truncate(path.c_str(), static_cast<off_t>(valid_bytes)) != 0) ioError(path, "truncate");
    file_ = std::fopen(path.c_str(), "ab");
    if (!file_) ioError(path, "cannot open the journal for appending");
    return;
  }
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) ioError(path, "cannot create the journal");
  const std::string recorded = recordedStamp(stamp);
  const std::uint64_t hash = fnv1a64(recorded), length = recorded.size();
  if (std::fwrite(kHeaderMagic, sizeof(kHeaderMagic), 1, file_) != 1 ||
      std::fwrite(&hash, sizeof(hash), 1, file_) != 1 ||
      std::fwrite(&length, sizeof(length), 1, file_) != 1 ||
      std::fwrite(recorded.data(), 1, recorded.size(), file_) != recorded.size() ||
      std::fflush(file_) != 0)
    ioError(path, "cannot write the journal header");
}

JournalWriter::~JournalWriter() {
  if (file_) std::fclose(file_);
}

void JournalWriter::write(const Trajectory& t) {
  const Buffer b = serialise(t);
  const std::uint64_t size = b.data().size(), sum = fnvBytes(b.data().data(), size);
  if (std::fwrite(&kRecordMagic, sizeof(kRecordMagic), 1, file_) != 1 ||
      std::fwrite(&size, sizeof(size), 1, file_) != 1 ||
      std::fwrite(b.data().data(), 1, size, file_) != size ||
      std::fwrite(&sum, sizeof(sum), 1, file_) != 1 || std::fflush(file_) != 0)
    ioError(path_, "cannot append to the journal (disk full?)");
}

void JournalWriter::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(path_.c_str());
}

void JournalWriter::sync() {
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) ioError(path_, "fsync");
}

JournalScan scanJournal(const std::string& path, const std::string& stamp) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open the run journal");
  JournalScan scan;
  try {
    checkStamp(f, path, stamp);
  } catch (...) {
    std::fclose(f);
    throw;
  }
  std::uint64_t pos = static_cast<std::uint64_t>(std::ftell(f));
  scan.valid_bytes = pos;
  std::vector<char> payload;
  for (;;) {
    std::uint32_t m = 0;
    std::uint64_t size = 0, sum = 0;
    if (std::fread(&m, sizeof(m), 1, f) != 1) break;  // clean end
    if (m != kRecordMagic || std::fread(&size, sizeof(size), 1, f) != 1 || size > (1ull << 34)) {
      scan.torn_tail = true;
      break;
    }
    payload.resize(size);
    if (std::fread(payload.data(), 1, size, f) != size || std::fread(&sum, sizeof(sum), 1, f) != 1 ||
        sum != fnvBytes(payload.data(), size)) {
      scan.torn_tail = true;
      break;
    }
    const std::uint64_t payload_offset = pos + sizeof(m) + sizeof(size);
    Reader r(payload.data(), size);
    JournalEntry e;
    e.id = r.get<int>();
    e.offset = payload_offset;
    const Trajectory t = deserialise(payload.data(), size);
    e.n_samples = t.samples.size();
    e.n_events = t.events.size();
    scan.entries.push_back(e);
    pos = payload_offset + size + sizeof(sum);
    scan.valid_bytes = pos;
  }
  std::fclose(f);
  return scan;
}

namespace {

constexpr const char* kInputPrefix = "#input ";

/// A stamp split into its input-file lines (file -> size and digest) and the other lines.
struct StampParts {
  std::map<std::string, std::string> inputs;
  std::vector<std::string> config;
};

StampParts splitStamp(const std::string& stamp) {
  StampParts parts;
  std::istringstream in(stamp);
  for (std::string line; std::getline(in, line);) {
    const std::size_t colon = line.rfind(": ");
    if (line.rfind(kInputPrefix, 0) == 0 && colon != std::string::npos) {
      const std::size_t from = std::char_traits<char>::length(kInputPrefix);
      parts.inputs[line.substr(from, colon - from)] = line.substr(colon + 2);
    } else {
      parts.config.push_back(line);
    }
  }
  return parts;
}

/// The 16 hex digits of a configuration line's FNV-1a digest: what the journal keeps of it.
std::string lineDigest(const std::string& line) {
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << fnv1a64(line);
  return s.str();
}

/// The first input file that changed, appeared or is no longer read, or "".
std::string inputDifference(const StampParts& was, const StampParts& now) {
  for (const auto& [file, stamp] : now.inputs) {
    const auto it = was.inputs.find(file);
    if (it == was.inputs.end()) return "the run now reads " + file + ", which it did not";
    if (it->second != stamp)
      return file + " changed since the journal was written (was " + it->second + ", now " +
             stamp + ")";
  }
  for (const auto& [file, stamp] : was.inputs)
    if (!now.inputs.count(file)) return "the run no longer reads " + file;
  return "";
}

}  // namespace

std::string inputsStamp(std::vector<std::string> files) {
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  std::string lines;
  for (const auto& f : files) lines += kInputPrefix + f + ": " + fileStamp(f) + "\n";
  return lines;
}

std::string recordedStamp(const std::string& stamp) {
  std::istringstream in(stamp);
  std::string recorded;
  for (std::string line; std::getline(in, line);)
    recorded += (line.rfind(kInputPrefix, 0) == 0 ? line : lineDigest(line)) + "\n";
  return recorded;
}

std::string stampDifference(const std::string& was, const std::string& now) {
  const StampParts a = splitStamp(was), b = splitStamp(now);
  const std::string input = inputDifference(a, b);
  if (!input.empty()) return input;
  const std::size_t n = std::min(a.config.size(), b.config.size());
  for (std::size_t i = 0; i < n; ++i)
    if (a.config[i] != lineDigest(b.config[i]))
      return "the configuration differs at '" + b.config[i] + "' (the journal's run had "
             "another line there)";
  if (a.config.size() < b.config.size())
    return "the configuration has more lines, from '" + b.config[n] + "'";
  if (b.config.size() < a.config.size()) return "the configuration has fewer lines";
  return "";
}

Trajectory readJournalRecord(const std::string& path, std::uint64_t offset) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) ioError(path, "cannot open the journal");
  std::uint64_t size = 0;
  std::vector<char> payload;
  const bool ok = std::fseek(f, static_cast<long>(offset - sizeof(size)), SEEK_SET) == 0 &&
                  std::fread(&size, sizeof(size), 1, f) == 1 &&
                  (payload.resize(size), std::fread(payload.data(), 1, size, f) == size);
  std::fclose(f);
  if (!ok) throw std::runtime_error(path + ": cannot read the journal record at " + std::to_string(offset));
  return deserialise(payload.data(), size);
}

}  // namespace dustflow
