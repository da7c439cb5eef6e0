#pragma once

// `hexapod-log plot`: PNG plots of a log with gnuplot (pngcairo terminal of Debian's
// gnuplot-nox): foot height per leg (the paper's Fig. 4), a gait diagram (which feet are in
// the air when), joint angles commanded vs measured, body pose (sim truth, else IMU).
//
// PlotDataBuilder and MakePlotFiles are pure (events in, file contents out); gnuplot.h writes
// the files and runs gnuplot.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "logger/log_event.h"

namespace hexapod::logger {

enum class TimeBase {
  kLog,    // the event's timestamp in the log (one clock for every channel)
  kUtime,  // the message's own utime (controller / sim time; faster than real in lockstep)
};

struct Sample {
  double t_s = 0;              // seconds since the first plotted event of the log
  std::vector<double> values;  // per series
};

struct PlotData {
  std::vector<Sample> foot_z;       // gait status: 6 foot heights z, m (centre frame)
  std::vector<Sample> lifted;       // gait status: 6 flags, 1 = foot in the air
  std::vector<Sample> joint_cmd;    // 18 commanded angles, rad
  std::vector<Sample> joint_state;  // 18 measured angles, rad (NaN where not valid)
  std::vector<Sample> body_pose;    // x, y, z (m), roll, pitch, yaw (rad)
  std::string pose_source;          // "sim truth", "IMU" or ""
  int64_t skipped = 0;              // events that did not decode
};

namespace internal {
struct RawSeries {
  std::vector<int64_t> t_us;
  std::vector<std::vector<double>> values;
  void Add(int64_t t, std::vector<double> v) {
    t_us.push_back(t);
    values.push_back(std::move(v));
  }
};
}  // namespace internal

/// Collects the plotted series from a log's events, in log order. Times are seconds since
/// the first plotted event in `time_base`'s clock (for kUtime: since the smallest utime among
/// the plotted channels).
class PlotDataBuilder {
 public:
  explicit PlotDataBuilder(TimeBase time_base) : time_base_(time_base) {}
  void Add(const Event& event);
  PlotData Finish() const;

 private:
  TimeBase time_base_;
  internal::RawSeries foot_z_, lifted_, cmd_, state_, truth_, imu_;
  int64_t skipped_ = 0;
};

/// The data files and gnuplot scripts for the plots the data allows, by file name; each
/// script writes NAME.png. `notes` gets one line per plot left out and why.
std::map<std::string, std::string> MakePlotFiles(const PlotData& data, TimeBase time_base,
                                                 std::vector<std::string>* notes);

}  // namespace hexapod::logger
