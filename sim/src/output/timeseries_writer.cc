#include "touchdown/sim/timeseries_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "touchdown/core/error.h"
#include "touchdown/core/yaml_reader.h"  // DidYouMeanHint
#include "touchdown/sim/problem_spec.h"  // kMaxOutputDigits

namespace touchdown::sim {

namespace {

constexpr size_t kFlushBytes = size_t{1} << 20;  // write to the file every ~1 MiB
constexpr size_t kMaxNumberChars = 32;           // shortest round-trip double fits in 24

std::string SystemError(int err) { return std::strerror(err); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// TimeseriesWriter

TimeseriesWriter::TimeseriesWriter(const std::string& dir, const std::string& file_name,
                                   int significant_digits)
    : digits_(significant_digits) {
  namespace fs = std::filesystem;
  TD_CHECK(digits_ >= 0 && digits_ <= kMaxOutputDigits,
           "TimeseriesWriter: significant digits " + std::to_string(digits_) + " not in [0, " +
               std::to_string(kMaxOutputDigits) + "]");
  if (!dir.empty()) {
    std::error_code ec;
    fs::create_directories(fs::path(dir), ec);
    if (ec) {
      throw IoError("create output directory", dir, ec.message());
    }
  }
  path_ = dir.empty() ? file_name : (fs::path(dir) / file_name).string();
  errno = 0;
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw IoError("open for writing", path_, SystemError(errno));
  }
  buffer_.reserve(kFlushBytes + 4096);
}

TimeseriesWriter::~TimeseriesWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "touchdown: error closing %s: %s\n", path_.c_str(), e.what());
  }
}

void TimeseriesWriter::SetColumns(std::vector<std::string> names) {
  TD_CHECK(file_ != nullptr, "TimeseriesWriter::SetColumns after Close");
  TD_CHECK(!header_written_, "TimeseriesWriter::SetColumns called twice");
  std::set<std::string> seen{"time"};
  for (const std::string& name : names) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
      throw InputError("timeseries channel name '" + name +
                       "' is empty or contains a comma, quote or line break; rename the "
                       "component");
    }
    if (!seen.insert(name).second) {
      throw InputError("timeseries channel name '" + name +
                       "' appears twice (or is 'time'); component names must be unique");
    }
  }
  columns_ = std::move(names);
  buffer_ += "time";
  for (const std::string& name : columns_) {
    buffer_ += ',';
    buffer_ += name;
  }
  buffer_ += '\n';
  header_written_ = true;
}

void TimeseriesWriter::AppendNumber(double v, int digits) {
  char text[kMaxNumberChars];
  const std::to_chars_result r =
      digits == 0 ? std::to_chars(text, text + sizeof(text), v)
                  : std::to_chars(text, text + sizeof(text), v, std::chars_format::general, digits);
  TD_CHECK(r.ec == std::errc(), "std::to_chars failed for a double");
  buffer_.append(text, r.ptr);
}

void TimeseriesWriter::WriteRow(double t, const double* values, size_t n) {
  TD_CHECK(file_ != nullptr, "TimeseriesWriter::WriteRow after Close");
  TD_CHECK(header_written_, "TimeseriesWriter::WriteRow before SetColumns");
  TD_CHECK(n == columns_.size(), "TimeseriesWriter::WriteRow got " + std::to_string(n) +
                                     " values for " + std::to_string(columns_.size()) + " columns");
  TD_CHECK(n == 0 || values != nullptr, "TimeseriesWriter::WriteRow: null values");
  AppendNumber(t, 0);
  for (size_t i = 0; i < n; ++i) {
    buffer_ += ',';
    AppendNumber(values[i], digits_);
  }
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() >= kFlushBytes) WriteBuffer();
}

void TimeseriesWriter::WriteBuffer() {
  if (buffer_.empty()) return;
  errno = 0;
  const size_t written = std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  if (written != buffer_.size()) {
    const int err = errno;
    buffer_.clear();
    throw IoError("write", path_, err != 0 ? SystemError(err) : std::string("short write"));
  }
  buffer_.clear();
}

void TimeseriesWriter::Flush() {
  TD_CHECK(file_ != nullptr, "TimeseriesWriter::Flush after Close");
  WriteBuffer();
  errno = 0;
  if (std::fflush(file_) != 0) {
    throw IoError("write", path_, SystemError(errno));
  }
}

void TimeseriesWriter::Close() {
  if (file_ == nullptr) return;
  std::FILE* f = file_;
  std::optional<IoError> error;
  try {
    WriteBuffer();
  } catch (const IoError& e) {
    error = e;
  }
  file_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0 && !error) error = IoError("close", path_, SystemError(errno));
  if (error) throw *error;
}

}  // namespace touchdown::sim
