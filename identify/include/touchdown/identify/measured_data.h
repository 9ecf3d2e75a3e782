#pragma once
/// Measured drop-test data: a CSV file with a `time` column (s) and any subset of the simulator's
/// channels (docs/identify.md), at any sample rate, uniform or not. Strict: every bad cell is a
/// touchdown::InputError naming the file, the row (1-based data row, and the line) and the column:
/// missing or unknown column, duplicated column, empty cell, NaN or infinite value, text in a
/// number, a row with too few or too many cells, time not strictly increasing (non-monotonic or
/// duplicated). Resampling onto the simulation's samples uses Boost.Math's PCHIP interpolator.
#include <memory>
#include <string>
#include <vector>

namespace touchdown::identify {

struct MeasuredData {
  std::string file;                          ///< path as given (for messages)
  std::vector<double> time;                  ///< s, strictly increasing (rows)
  std::vector<std::string> channels;         ///< column names after `time`, file order
  std::vector<std::vector<double>> columns;  ///< columns[c][row], channel units

  int rows() const { return static_cast<int>(time.size()); }
  /// Index of a channel, -1 if absent.
  int Find(const std::string& channel) const;
  /// The column of a channel; throws InputError ("missing column", with the header's names and
  /// a did-you-mean) if absent.
  const std::vector<double>& Column(const std::string& channel) const;
};

/// Reads a measured CSV. `known_channels` (the model's channels) decides which column names
/// are valid; empty accepts any name. Throws InputError as described above.
MeasuredData LoadMeasuredData(const std::string& path,
                              const std::vector<std::string>& known_channels = {});
/// Same from text; `file_label` names it in messages.
MeasuredData ParseMeasuredData(const std::string& text, const std::string& file_label,
                               const std::vector<std::string>& known_channels = {});

/// Shape-preserving piecewise cubic (PCHIP, Boost.Math) through one measured column: values and
/// first derivatives at any time inside [time.front(), time.back()]. Needs >= 4 samples; data on
/// the same grid as the query is returned exactly.
class ChannelInterpolant {
 public:
  ChannelInterpolant(const MeasuredData& data, const std::string& channel);
  ~ChannelInterpolant();
  ChannelInterpolant(ChannelInterpolant&&) noexcept;
  ChannelInterpolant& operator=(ChannelInterpolant&&) noexcept;

  double operator()(double t) const;  ///< value at t (channel unit)
  double Prime(double t) const;       ///< d/dt at t (channel unit / s)
  /// Values at every t of `times` (each inside the record: TD_CHECKed).
  std::vector<double> At(const std::vector<double>& times) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Checks that [from, to] lies inside the record; throws InputError naming the file, its time
/// span and the window's key path/location otherwise.
void CheckCovers(const MeasuredData& data, double from, double to, const std::string& where);

}  // namespace touchdown::identify
