#include "logger/export.h"

#include <charconv>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

namespace hexapod::logger {
namespace {

template <class T>
std::string Number(T value) {
  if constexpr (std::is_same_v<T, int8_t>) {
    return std::to_string(int{value});
  } else {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
    return ec == std::errc() ? std::string(buf, end) : std::string("?");
  }
}

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

template <class T>
nlohmann::ordered_json JsonValue(const T& v, bool as_bool) {
  if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (std::is_arithmetic_v<T>) {
    if (as_bool) return v != 0;
    if constexpr (std::is_same_v<T, int8_t>) return int{v};
    return v;
  } else {
    auto array = nlohmann::ordered_json::array();
    for (const auto& element : v) array.push_back(JsonValue(element, as_bool));
    return array;
  }
}

class JsonVisitor {
 public:
  explicit JsonVisitor(nlohmann::ordered_json* object) : object_(object) {}
  template <class T>
  void Field(const char* name, const T& value, Labels labels = {}) {
    (*object_)[name] = JsonValue(value, false);
    if constexpr (std::is_integral_v<T>) {
      if (labels.value_name) (*object_)[std::string(name) + "_name"] = labels.value_name(value);
    }
  }
  template <class T>
  void Bool(const char* name, const T& value, Labels = {}) {
    (*object_)[name] = JsonValue(value, true);
  }

 private:
  nlohmann::ordered_json* object_;
};

// One event as a JSON line: channel, log_utime, then every field by name.
template <class T>
std::string JsonLineOf(const Event& ev, const T& msg) {
  nlohmann::ordered_json object;
  object["channel"] = ev.channel;
  object["log_utime"] = ev.log_utime;
  JsonVisitor visitor(&object);
  VisitFields(msg, visitor);
  // Strings from the bus may hold any bytes: invalid UTF-8 becomes U+FFFD.
  return object.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

using internal::Column;

template <class T>
int64_t Length(const T& value) {
  if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
    (void)value;
    return -1;
  } else {
    return static_cast<int64_t>(std::size(value));
  }
}

// Pass 1: the columns, with the longest length seen for variable-length arrays.
class ShapeVisitor {
 public:
  explicit ShapeVisitor(std::vector<Column>* columns) : columns_(columns) {}
  template <class T>
  void Field(const char* name, const T& value, Labels labels = {}) {
    if (index_ == columns_->size()) columns_->push_back({name, Length(value), labels});
    Column& column = (*columns_)[index_++];
    column.length = std::max(column.length, Length(value));
  }
  template <class T>
  void Bool(const char* name, const T& value, Labels labels = {}) {
    Field(name, value, labels);
  }

 private:
  std::vector<Column>* columns_;
  size_t index_ = 0;
};

template <class T>
std::string Cell(const T& v, bool as_bool) {
  if constexpr (std::is_same_v<T, std::string>) {
    return CsvCell(v);
  } else {
    return as_bool ? (v != 0 ? "true" : "false") : Number(v);
  }
}

// Pass 2: one row.
class RowVisitor {
 public:
  RowVisitor(const std::vector<Column>& columns, std::string* row) : columns_(columns), row_(row) {}
  template <class T>
  void Field(const char* name, const T& value, Labels = {}) {
    Add(name, value, false);
  }
  template <class T>
  void Bool(const char* name, const T& value, Labels = {}) {
    Add(name, value, true);
  }

 private:
  template <class T>
  void Add(const char*, const T& value, bool as_bool) {
    const Column& column = columns_[index_++];
    if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
      row_->push_back(',');
      *row_ += Cell(value, as_bool);
      if constexpr (std::is_integral_v<T>) {
        if (column.labels.value_name) *row_ += "," + CsvCell(column.labels.value_name(value));
      }
    } else {
      int64_t i = 0;
      for (const auto& element : value) {
        row_->push_back(',');
        *row_ += Cell(element, as_bool);
        ++i;
      }
      for (; i < column.length; ++i) *row_ += ",";
    }
  }
  const std::vector<Column>& columns_;
  std::string* row_;
  size_t index_ = 0;
};

std::string ChannelList(const std::map<std::string, int64_t>& counts) {
  std::string list;
  for (const auto& [name, count] : counts) {
    list += (list.empty() ? "" : ", ") + name + " (" + std::to_string(count) + ")";
  }
  return list.empty() ? "no events at all" : list;
}

}  // namespace

ChannelExporter::ChannelExporter(std::string channel, ExportFormat format)
    : channel_(std::move(channel)), format_(format) {}

std::string ChannelExporter::Scan(const Event& ev) {
  ++channel_counts_[ev.channel];
  if (ev.channel != channel_) return "";
  const std::string type = DetectType(ev.channel, ev.data, ev.size);
  if (type.empty()) {
    if (TypeForChannel(channel_).empty()) {
      ++stats_.unknown;
    } else {
      ++stats_.malformed;
    }
    return "";
  }
  if (stats_.type_name.empty()) stats_.type_name = type;
  if (format_ == ExportFormat::kCsv && type != stats_.type_name) {
    ++stats_.other_type;
    return "";
  }
  std::string line;
  const DecodeResult result = DecodeAs(type, ev.data, ev.size, [&](const auto& msg) {
    if (format_ == ExportFormat::kJsonl) {
      line = JsonLineOf(ev, msg);
    } else {
      ShapeVisitor visitor(&columns_);
      VisitFields(msg, visitor);
    }
    ++stats_.exported;
  });
  if (result != DecodeResult::kOk) ++stats_.malformed;
  return line;
}

std::string ChannelExporter::Header() const {
  if (stats_.type_name.empty()) {
    std::string why;
    if (channel_counts_.count(channel_) == 0) {
      why = "channel '" + channel_ + "' is not in the log";
    } else {
      why = "channel '" + channel_ + "' holds no message of a known type (" +
            std::to_string(stats_.unknown) + " events of unknown type, " +
            std::to_string(stats_.malformed) + " malformed)";
    }
    throw std::runtime_error(why + "; the log holds: " + ChannelList(channel_counts_));
  }
  if (format_ != ExportFormat::kCsv) return "";
  std::string header = "channel,log_utime";
  for (const Column& column : columns_) {
    if (column.length < 0) {
      header += "," + column.name;
      if (column.labels.value_name) header += "," + column.name + "_name";
    } else {
      for (int64_t i = 0; i < column.length; ++i) {
        header += "," + column.name + "_" + ElementName(column.labels.elements, i);
      }
    }
  }
  return header + "\n";
}

std::optional<std::string> ChannelExporter::Row(const Event& ev) const {
  if (ev.channel != channel_) return std::nullopt;
  if (DetectType(ev.channel, ev.data, ev.size) != stats_.type_name) return std::nullopt;
  std::optional<std::string> row;
  DecodeAs(stats_.type_name, ev.data, ev.size, [&](const auto& msg) {
    row = CsvCell(ev.channel) + "," + std::to_string(ev.log_utime);
    RowVisitor visitor(columns_, &*row);
    VisitFields(msg, visitor);
    *row += "\n";
  });
  return row;
}

std::vector<std::string> ChannelExporter::Skipped() const {
  std::vector<std::string> lines;
  if (stats_.malformed > 0) {
    lines.push_back(channel_ + ": " + std::to_string(stats_.malformed) +
                    " malformed events skipped");
  }
  if (stats_.unknown > 0) {
    lines.push_back(channel_ + ": " + std::to_string(stats_.unknown) +
                    " events of unknown type skipped");
  }
  if (stats_.other_type > 0) {
    lines.push_back(channel_ + ": " + std::to_string(stats_.other_type) + " events not of type " +
                    stats_.type_name + " skipped (CSV holds one type)");
  }
  return lines;
}

std::optional<std::string> JsonLine(const Event& ev) {
  const std::string type = DetectType(ev.channel, ev.data, ev.size);
  if (type.empty()) return std::nullopt;
  std::string line;
  if (DecodeAs(type, ev.data, ev.size, [&](const auto& msg) { line = JsonLineOf(ev, msg); }) !=
      DecodeResult::kOk)
    return std::nullopt;
  return line;
}

}  // namespace hexapod::logger
