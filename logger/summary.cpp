#include "logger/summary.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>

#include "bus/int_arith.h"
#include "logger/message_fields.h"

namespace hexapod::logger {
namespace {

// Picks the loss-detection counter ("seq", else "tick") and the stream key (sender or
// source) of any message type.
class SequenceVisitor {
 public:
  template <class T>
  void Field(const char* name, const T& value, Labels = {}) {
    const std::string n = name;
    if constexpr (std::is_integral_v<T>) {
      if (n == "seq") {
        seq_field = "seq";
        seq = value;
      } else if (n == "tick" && seq_field != "seq") {
        seq_field = "tick";
        seq = value;
      } else if (n == "source") {
        stream = "source " + std::to_string(value);
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (n == "sender") stream = "sender " + value;
    } else {
      (void)value;
    }
  }
  template <class T>
  void Bool(const char*, const T&, Labels = {}) {}

  std::string seq_field;
  int64_t seq = 0;
  std::string stream;
};

std::string Seconds(int64_t us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(us) * 1e-6);
  return buf;
}

}  // namespace

void LogSummarizer::Add(const Event& event) {
  const Event* ev = &event;
  ++out_.events;
  if (out_.events == 1) out_.first_log_utime = ev->log_utime;
  out_.last_log_utime = ev->log_utime;
  if (IsLcmSelfTest(ev->channel)) {
    ++out_.self_test_events;
    return;
  }
  internal::ChannelAccumulator& acc = channels_[ev->channel];
  ChannelSummary& s = acc.summary;
  const bool marker = ev->channel == channels::kLoggerMark;
  if (s.events == 0) {
    s.channel = ev->channel;
    s.first_log_utime = ev->log_utime;
  } else if (!marker) {  // the stop marker's events are no stream: no gaps, no rate
    const int64_t gap = bus::SaturatingSub(ev->log_utime, s.last_log_utime);
    acc.gaps.push_back(gap);
    if (gap > s.max_gap_us) {
      s.max_gap_us = gap;
      s.max_gap_at_us = s.last_log_utime;
    }
  }
  ++s.events;
  s.last_log_utime = ev->log_utime;

  if (marker) {
    s.type_name = "(stop marker)";  // hexapod-log record's own, raw text
    return;
  }
  const std::string type = DetectType(ev->channel, ev->data, ev->size);
  if (type.empty()) {
    if (TypeForChannel(ev->channel).empty()) {
      ++s.unknown;
    } else {
      ++s.malformed;
    }
    return;
  }
  if (s.type_name.empty()) s.type_name = type;
  const DecodeResult result = DecodeAs(type, ev->data, ev->size, [&](const auto& msg) {
    if constexpr (std::is_same_v<std::decay_t<decltype(msg)>, sim_settings_t>) NoteWorld(msg);
    SequenceVisitor seq;
    VisitFields(msg, seq);
    if (seq.seq_field.empty()) return;
    s.seq_field = seq.seq_field;
    auto it = acc.last_seq.find(seq.stream);
    if (it != acc.last_seq.end()) {
      const int64_t step = bus::SaturatingSub(seq.seq, it->second);  // forged: any value
      if (step > 0) ++acc.steps[step];
      if (step <= 0) ++s.out_of_order;
      it->second = seq.seq;
    } else {
      acc.last_seq.emplace(seq.stream, seq.seq);
    }
  });
  if (result != DecodeResult::kOk) ++s.malformed;
}

void LogSummarizer::NoteWorld(const sim_settings_t& m) {
  SimWorld w;
  w.terrain_path = m.terrain_path;
  w.terrain_hash = m.terrain_hash;
  w.sim_config_path = m.sim_config_path;
  w.sim_config_hash = m.sim_config_hash;
  w.seed = m.seed;
  if (out_.sim_world) {
    const SimWorld& o = *out_.sim_world;
    w.changes = o.changes;
    if (o.terrain_path != w.terrain_path || o.terrain_hash != w.terrain_hash ||
        o.sim_config_path != w.sim_config_path || o.sim_config_hash != w.sim_config_hash ||
        o.seed != w.seed)
      ++w.changes;
  }
  out_.sim_world = w;
}

LogSummary LogSummarizer::Finish() const {
  LogSummary out = out_;
  for (const auto& [name, acc] : channels_) {
    ChannelSummary s = acc.summary;
    s.streams = static_cast<int64_t>(acc.last_seq.size());
    if (s.max_gap_at_us >= 0)
      s.max_gap_at_us = bus::SaturatingSub(s.max_gap_at_us, out.first_log_utime);
    // The usual step: the most frequent one (1 for seq; the publication period in ticks for
    // a message sent every N ticks). Larger steps are whole multiples of it missing.
    int64_t usual = 1, most = 0;
    for (const auto& [step, count] : acc.steps) {
      if (count > most) usual = step, most = count;
    }
    for (const auto& [step, count] : acc.steps) {
      if (step <= usual) continue;
      // step / usual rounded (without step + usual / 2, which a forged step overflows).
      const int64_t multiple = step / usual + (step % usual >= (usual + 1) / 2 ? 1 : 0);
      s.dropped = bus::SaturatingAdd(s.dropped, bus::SaturatingMul(count, multiple - 1));
    }
    if (!acc.gaps.empty()) {
      std::vector<int64_t> sorted = acc.gaps;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      s.median_gap_us = sorted[sorted.size() / 2];
      for (int64_t gap : acc.gaps) {
        if (gap > bus::SaturatingMul(3, s.median_gap_us)) ++s.long_gaps;
      }
      const int64_t span = bus::SaturatingSub(s.last_log_utime, s.first_log_utime);
      if (span > 0) s.rate_hz = static_cast<double>(s.events - 1) * 1e6 / static_cast<double>(span);
    }
    out.channels.push_back(s);
  }
  return out;
}

namespace {
std::string Fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}
}  // namespace

std::string FormatSummary(const LogSummary& summary) {
  std::string text;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%s: %" PRId64 " bytes, %" PRId64 " events over %s s (%" PRId64
      " LCM_SELF_TEST events ignored)\n",
      summary.path.c_str(), summary.file_bytes, summary.events,
      Seconds(bus::SaturatingSub(summary.last_log_utime, summary.first_log_utime)).c_str(),
      summary.self_test_events);
  text += line;
  std::snprintf(line, sizeof line, "%-22s %-15s %8s %9s %9s %9s %10s %6s %5s %8s %6s %8s %7s\n",
                "channel", "type", "events", "rate_Hz", "median_s", "max_gap_s", "max_gap_at",
                "long", "seq", "streams", "dropped", "reorder", "bad");
  text += line;
  for (const ChannelSummary& c : summary.channels) {
    const bool no_gaps = c.max_gap_at_us < 0;  // one event, or the stop marker
    std::snprintf(line, sizeof line,
                  "%-22s %-15s %8" PRId64 " %9s %9s %9s %10s %6" PRId64 " %5s %8" PRId64
                  " %6" PRId64 " %8" PRId64 " %7" PRId64 "\n",
                  c.channel.c_str(), c.type_name.empty() ? "(unknown)" : c.type_name.c_str(),
                  c.events, no_gaps ? "-" : Fixed2(c.rate_hz).c_str(),
                  no_gaps ? "-" : Seconds(c.median_gap_us).c_str(),
                  no_gaps ? "-" : Seconds(c.max_gap_us).c_str(),
                  no_gaps ? "-" : Seconds(c.max_gap_at_us).c_str(), c.long_gaps,
                  c.seq_field.empty() ? "-" : c.seq_field.c_str(), c.streams, c.dropped,
                  c.out_of_order, c.malformed + c.unknown);
    text += line;
  }
  text +=
      "(rate, gaps: log time; long = gaps over 3x the median; dropped = messages missing per "
      "stream, by its usual step; reorder = repeated or backwards; bad = malformed or "
      "unknown)\n";
  for (const ChannelSummary& c : summary.channels) {
    if (c.unknown > 0) {
      text += "note: " + c.channel + ": " + std::to_string(c.unknown) +
              " events of unknown type (not a hexapod message)\n";
    }
    if (c.malformed > 0) {
      text += "note: " + c.channel + ": " + std::to_string(c.malformed) +
              " malformed events (do not decode as " +
              (c.type_name.empty() ? TypeForChannel(c.channel) : c.type_name) + ")\n";
    }
  }
  if (const auto& w = summary.sim_world) {
    std::snprintf(line, sizeof line,
                  "sim world: terrain %s (hash %016" PRIx64 "), sim config %s (hash %016" PRIx64
                  "), seed %" PRId64 "\n",
                  w->terrain_path.empty() ? "flat" : w->terrain_path.c_str(),
                  static_cast<uint64_t>(w->terrain_hash), w->sim_config_path.c_str(),
                  static_cast<uint64_t>(w->sim_config_hash), w->seed);
    text += line;
    if (w->changes > 0)
      text += "note: the sim settings changed " + std::to_string(w->changes) +
              " times during the log (the last ones are shown)\n";
  }
  for (const ReadIssue& issue : summary.issues) text += "damaged: " + issue.what + "\n";
  return text;
}

}  // namespace hexapod::logger
