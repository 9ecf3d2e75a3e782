#pragma once
/// Streaming writer of DIR/timeseries.csv and the CSV sample sink of Simulate() (the reader is
/// touchdown/core/csv_reader.h). Write failures throw IoError (touchdown/core/error.h).
///
/// Format: a header line `time,<channel>,...`, then one line per sample; values are written with
/// std::to_chars' shortest round-trip representation, so reading them back with std::from_chars
/// (CsvReader) gives the bitwise-identical doubles, or, with `significant_digits` d in
/// 1..17, the channel values (not `time`) as the nearest decimal of d significant digits
/// (std::to_chars general format, as printf's %.<d>g: trailing zeros dropped, an exponent when
/// the decimal exponent is below -4 or at least d). Non-finite values are written as `nan`,
/// `inf`, `-inf`. Units are those of each channel (docs/outputs.md: time s, positions m,
/// forces N, speeds rad/s).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "touchdown/core/csv_reader.h"
#include "touchdown/sim/sample_sink.h"

namespace touchdown::sim {

/// Writes timeseries.csv one row at a time through a large in-memory buffer (flushed to the file
/// every ~1 MiB, on Flush() and on Close()); nothing but the buffer is kept in memory.
class TimeseriesWriter {
 public:
  /// Creates `dir` (and its parents) if needed and opens (truncates) dir/file_name.
  /// Throws IoError naming the path and the system error on failure.
  /// significant_digits: of the channel values, 1..kMaxOutputDigits (17); 0 = shortest
  /// round-trip (TD_CHECK: in range). `time` is always written shortest round-trip, so the
  /// samples stay distinct and in order.
  explicit TimeseriesWriter(const std::string& dir, const std::string& file_name = "timeseries.csv",
                            int significant_digits = 0);
  ~TimeseriesWriter();  ///< Close(); a failure there is reported on stderr (no throw)
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  /// Channel names (without `time`); writes the header `time,<names...>`. Call exactly once,
  /// before the first row. Throws InputError for a name that is empty, duplicated, `time`, or
  /// contains a comma, quote, or line break (it would corrupt the CSV).
  void SetColumns(std::vector<std::string> names);

  /// One sample: time t (s) and `n` channel values in SetColumns order; n must equal the number
  /// of columns (TD_CHECK: a mismatch is a programming error).
  void WriteRow(double t, const double* values, size_t n);
  void WriteRow(double t, const std::vector<double>& values) {
    WriteRow(t, values.data(), values.size());
  }

  /// Writes the buffer to the file and flushes the stream (so an interrupted run keeps the rows
  /// written so far). Throws std::runtime_error on a write error.
  void Flush();
  /// Flush and close; further writes are errors. Idempotent. Throws std::runtime_error on a write
  /// or close error (e.g. disk full).
  void Close();

  const std::string& path() const { return path_; }  ///< dir/file_name
  const std::vector<std::string>& columns() const { return columns_; }
  int64_t rows_written() const { return rows_; }
  bool is_open() const { return file_ != nullptr; }
  int significant_digits() const { return digits_; }  ///< 0 = shortest round-trip

 private:
  void AppendNumber(double v, int digits);  // digits 0: shortest round-trip
  void WriteBuffer();                       // buffer -> FILE*, throws on error

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  std::vector<std::string> columns_;
  bool header_written_ = false;
  int64_t rows_ = 0;
  int digits_ = 0;
};

/// The CSV file as a SampleSink: Begin writes the header, Sample a row, End closes the file.
/// The file is opened (created, truncated) by the constructor, which throws std::runtime_error
/// naming the path when it cannot; a write error during the run (e.g. disk full) ends the run
/// with status failed and the error in the summary's message.
class CsvSampleSink : public SampleSink {
 public:
  /// significant_digits: as for TimeseriesWriter (simulation.output_digits).
  explicit CsvSampleSink(const std::string& dir, const std::string& file_name = "timeseries.csv",
                         int significant_digits = 0)
      : writer_(dir, file_name, significant_digits) {}
  void Begin(const std::vector<std::string>& channels) override { writer_.SetColumns(channels); }
  void Sample(double t, const double* values, size_t n) override { writer_.WriteRow(t, values, n); }
  void End() override { writer_.Close(); }
  const TimeseriesWriter& writer() const { return writer_; }

 private:
  TimeseriesWriter writer_;
};

}  // namespace touchdown::sim
