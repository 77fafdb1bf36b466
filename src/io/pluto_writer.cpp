// PLUTO-format writer for synthetic series (docs/ttau_wind.md "Synthetic wind").
#include "dustflow/io/pluto_writer.h"
#include "dustflow/io/byte_order.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace dustflow {
namespace {

std::string fileName(int index, const std::string& variable, PlutoPrecision p, bool multiple) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "data.%04d.", index);
  std::string name = buf;
  if (multiple) name += variable + ".";
  return name + (p == PlutoPrecision::Double ? "dbl" : "flt");
}

void appendWords(std::vector<char>& out, const std::vector<double>& v, PlutoPrecision p,
                 bool swap) {
  for (double x : v) {
    char word[8];
    std::size_t w = 8;
    if (p == PlutoPrecision::Double) {
      std::memcpy(word, &x, 8);
    } else {
      const float f = static_cast<float>(x);
      std::memcpy(word, &f, 4);
      w = 4;
    }
    if (swap) std::reverse(word, word + w);
    out.insert(out.end(), word, word + w);
  }
}

void writeBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void writePlutoGrid(const std::string& path, const PlutoGrid& grid) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  std::fprintf(f, "# ******************************************************\n");
  std::fprintf(f, "# PLUTO 4.4 Grid File (written by dustflow make-wind)\n#\n");
  std::fprintf(f, "# DIMENSIONS: %d\n", grid.dimensions);
  std::fprintf(f, "# GEOMETRY:   %s\n", toString(grid.geometry));
  for (int a = 0; a < grid.dimensions; ++a) {
    std::fprintf(f, "# X%d: [ %f,  %f], %zu point(s), 0 ghosts\n", a + 1, grid.x[a].lower(),
                 grid.x[a].upper(), grid.x[a].size());
  }
  std::fprintf(f, "# ******************************************************\n");
  for (const auto& ax : grid.x) {
    std::fprintf(f, "%zu\n", ax.size());
    for (std::size_t i = 0; i < ax.size(); ++i)
      std::fprintf(f, " %zu   %.12e    %.12e\n", i + 1, ax.left[i], ax.right[i]);
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": cannot write");
}

PlutoSeriesWriter::PlutoSeriesWriter(std::string directory, PlutoGrid grid,
                                     PlutoPrecision precision, std::vector<std::string> variables,
                                     bool multiple_files, bool big_endian)
    : directory_(std::move(directory)),
      grid_(std::move(grid)),
      precision_(precision),
      variables_(std::move(variables)),
      multiple_files_(multiple_files),
      big_endian_(big_endian) {
  std::filesystem::create_directories(directory_);
  const std::string marker = directory_ + "/" + kIncompleteSeriesMarker;
  std::FILE* f = std::fopen(marker.c_str(), "w");
  if (!f) throw std::runtime_error(marker + ": cannot write");
  std::fprintf(f, "This PLUTO series is incomplete: its writer stopped before the last dump.\n"
                  "Write it again (dustflow make-wind); dustflow refuses to read it.\n");
  if (std::fclose(f) != 0) throw std::runtime_error(marker + ": cannot write");
  writePlutoGrid(directory_ + "/grid.out", grid_);
}

void PlutoSeriesWriter::finish() {
  const std::string marker = directory_ + "/" + kIncompleteSeriesMarker;
  if (std::remove(marker.c_str()) != 0) throw std::runtime_error(marker + ": cannot remove");
}

void PlutoSeriesWriter::writeDump(double time, const std::vector<std::vector<double>>& fields) {
  if (fields.size() != variables_.size())
    throw std::invalid_argument("PlutoSeriesWriter: wrong number of fields");
  for (const auto& f : fields)
    if (f.size() != grid_.cells()) throw std::invalid_argument("PlutoSeriesWriter: field size");
  const int index = dumpsWritten();
  const bool swap = big_endian_ != hostIsBigEndian();
  if (multiple_files_) {
    for (std::size_t v = 0; v < fields.size(); ++v) {
      std::vector<char> bytes;
      appendWords(bytes, fields[v], precision_, swap);
      writeBytes(directory_ + "/" + fileName(index, variables_[v], precision_, true), bytes);
    }
  } else {
    std::vector<char> bytes;
    for (const auto& f : fields) appendWords(bytes, f, precision_, swap);
    writeBytes(directory_ + "/" + fileName(index, "", precision_, false), bytes);
  }
  PlutoDumpEntry e;
  e.index = index;
  e.time = time;
  e.dt = entries_.empty() ? 0.0 : time - entries_.back().time;
  e.step = index;
  e.multiple_files = multiple_files_;
  e.big_endian = big_endian_;
  e.variables = variables_;
  entries_.push_back(e);
  const std::string list =
      directory_ + "/" + (precision_ == PlutoPrecision::Double ? "dbl" : "flt") + ".out";
  std::FILE* f = std::fopen(list.c_str(), "w");
  if (!f) throw std::runtime_error(list + ": cannot write");
  for (const auto& d : entries_) {
    std::fprintf(f, "%d %.15e %.6e %ld %s %s", d.index, d.time, d.dt, d.step,
                 d.multiple_files ? "multiple_files" : "single_file",
                 d.big_endian ? "big" : "little");
    for (const auto& v : d.variables) std::fprintf(f, " %s", v.c_str());
    std::fprintf(f, "\n");
  }
  if (std::fclose(f) != 0) throw std::runtime_error(list + ": cannot write");
}

}  // namespace dustflow
