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
  kUtime,  // the messages' own time (controller / sim time), every source on one clock
  kLog,    // the event's timestamp in the log: the logger's receive time
};

struct Sample {
  double t_s = 0;              // seconds since the first plotted event of the log
  std::vector<double> values;  // per series
};

/// Measured joints of one source (joint_state_t.source): 18 angles, rad, NaN where not valid.
struct JointStateSeries {
  std::string source;  // "sim", "hardware" or "source N"
  std::vector<Sample> samples;
};

struct PlotData {
  std::vector<Sample> foot_height;            // 6 heights of the feet above the ground, m
  std::string foot_height_source;             // kFootHeightFrom* or ""
  std::vector<Sample> lifted;                 // gait status: 6 flags, 1 = foot in the air
  std::vector<Sample> joint_cmd;              // 18 commanded angles, rad
  std::vector<JointStateSeries> joint_state;  // one per source, sim first
  std::vector<Sample> body_pose;              // x, y, z (m), roll, pitch, yaw (rad)
  std::string pose_source;                    // "sim truth", "IMU" or ""
  std::string time_reference;  // TimeBase::kUtime: the channel whose clock the axis is on
  int64_t skipped = 0;         // events that did not decode
};

/// Sim truth: world z of the foot centre minus the foot radius (the sole above the ground).
inline constexpr const char* kFootHeightFromTruth = "sim truth";
/// No sim truth: z of FK(commanded angles) above the lowest of the six feet at that tick.
inline constexpr const char* kFootHeightFromStatus = "gait status";

namespace internal {
struct RawSeries {
  std::vector<int64_t> log_us;    // the events' log timestamps
  std::vector<int64_t> utime_us;  // the messages' utime
  std::vector<std::vector<double>> values;
  void Add(int64_t log, int64_t utime, std::vector<double> v) {
    log_us.push_back(log);
    utime_us.push_back(utime);
    values.push_back(std::move(v));
  }
  bool empty() const { return log_us.empty(); }
};
}  // namespace internal

/// Collects the plotted series from a log's events, in log order. Times are seconds since
/// the first plotted event on `time_base`'s clock (for kUtime: the clock of the joint
/// commands, else gait status, sim truth, joint states, IMU; see plot_time.h).
/// `foot_radius_m`: subtracted from sim truth's foot centres (the description's foot_radius).
class PlotDataBuilder {
 public:
  explicit PlotDataBuilder(TimeBase time_base, double foot_radius_m = 0)
      : time_base_(time_base), foot_radius_m_(foot_radius_m) {}
  void Add(const Event& event);
  PlotData Finish() const;

 private:
  TimeBase time_base_;
  double foot_radius_m_;
  internal::RawSeries status_z_, lifted_, cmd_, truth_, truth_feet_z_, imu_;
  std::map<int, internal::RawSeries> state_;  // by joint_state_t.source
  int64_t skipped_ = 0;
};

/// The data files and gnuplot scripts for the plots the data allows, by file name; each
/// script writes NAME.png. `notes` gets one line per plot left out and why.
std::map<std::string, std::string> MakePlotFiles(const PlotData& data, TimeBase time_base,
                                                 std::vector<std::string>* notes);

}  // namespace hexapod::logger
