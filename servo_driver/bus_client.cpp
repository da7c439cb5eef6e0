#include "servo_driver/bus_client.h"

#include <algorithm>
#include <cmath>

namespace hexapod::servo {

int64_t BusClient::TimeoutUs(size_t request_bytes, size_t reply_bytes, int replies) const {
  const double wire_us = (request_bytes + reply_bytes) * 10.0 * 1e6 / timing_.baud;
  return static_cast<int64_t>(std::ceil(wire_us + replies * timing_.return_delay_us)) +
         timing_.margin_us;
}

int64_t BusClient::WireUs(size_t bytes) const {
  return static_cast<int64_t>(std::llround(bytes * 10.0 * 1e6 / timing_.baud));
}

void BusClient::NoteRequest(size_t request_bytes) {
  // A write call returns once the bytes are queued, before they are on the wire: a request
  // sent right after another goes out once the other's last byte has.
  last_request_end_us_ = std::max(bus_.NowUs(), last_request_end_us_) + WireUs(request_bytes);
}

void BusClient::NoteAlert(uint8_t id) {
  if (std::find(alerts_.begin(), alerts_.end(), id) == alerts_.end()) alerts_.push_back(id);
}

std::vector<uint8_t> BusClient::TakeAlerts() {
  std::vector<uint8_t> out;
  out.swap(alerts_);
  return out;
}

bool BusClient::DrainIfDirty() {
  if (!line_dirty_) return true;
  line_dirty_ = false;
  if (bus_.Drain(timing_.margin_us / 2, 4 * timing_.margin_us) == IoStatus::kPortLost) {
    ++counters_.port_errors;
    port_lost_ = true;
    return false;
  }
  return true;
}

std::vector<std::optional<Reply>> BusClient::Collect(const dxl::Bytes& request,
                                                     std::span<const uint8_t> ids,
                                                     int data_length) {
  std::vector<std::optional<Reply>> out(ids.size());
  if (ids.empty()) return out;
  if (!bus_.IsOpen()) {
    port_lost_ = true;
    return out;
  }
  if (!DrainIfDirty()) return out;
  ++counters_.transactions;
  dxl::StreamParser parser;
  size_t events = 0;  // replies seen, good or bad
  int64_t crc = 0, malformed = 0;
  std::vector<bool> seen(ids.size(), false);

  auto sink = [&](std::span<const uint8_t> bytes) {
    parser.Feed(bytes);
    while (auto e = parser.Next()) {
      using Type = dxl::StreamParser::EventType;
      if (e->type == Type::kCrcError) {
        ++crc;
        ++events;
        continue;
      }
      if (e->type == Type::kMalformed) {
        ++malformed;
        ++events;
        continue;
      }
      const dxl::Packet& p = e->packet;
      // An adapter that echoes what it sends hands our own instruction back: not a reply.
      if (p.instruction != dxl::instruction::kStatus) continue;
      ++events;
      if (!p.IsStatus()) {
        ++malformed;
        continue;
      }
      size_t k = 0;
      while (k < ids.size() && (ids[k] != p.id || seen[k])) ++k;
      if (k == ids.size()) {
        ++malformed;  // a reply from a servo we did not ask, or a second one
        continue;
      }
      seen[k] = true;
      if (p.Error() & dxl::error::kAlert) NoteAlert(p.id);
      if (p.Error() & dxl::error::kProcessMask) {
        ++counters_.status_errors;
        continue;
      }
      if (data_length >= 0 && p.Data().size() != static_cast<size_t>(data_length)) {
        ++malformed;
        continue;
      }
      out[k] = Reply{p.id, p.Error(), dxl::Bytes(p.Data().begin(), p.Data().end())};
    }
    return events >= ids.size();
  };

  const size_t reply_bytes = ids.size() * (dxl::kStatusOverhead + std::max(data_length, 4));
  NoteRequest(request.size());
  const IoStatus status = bus_.Transact(
      request, TimeoutUs(request.size(), reply_bytes, static_cast<int>(ids.size())), sink);
  counters_.crc_errors += crc;
  counters_.malformed += malformed;
  counters_.garbage_bytes += parser.garbage_bytes();
  if (status == IoStatus::kPortLost) {
    ++counters_.port_errors;
    port_lost_ = true;
    return std::vector<std::optional<Reply>>(ids.size());
  }
  const int64_t unseen = std::count(seen.begin(), seen.end(), false);
  counters_.timeouts += std::max<int64_t>(0, unseen - crc - malformed);
  // Replies may still be on their way (a slow servo, a late scheduler): let the line go
  // quiet before the next request instead of mistaking them for its replies.
  if (status == IoStatus::kTimeout || crc > 0 || malformed > 0) line_dirty_ = true;
  return out;
}

std::optional<Reply> BusClient::Ping(uint8_t id) {
  const uint8_t ids[] = {id};
  return Collect(dxl::Ping(id), ids, 3)[0];
}

std::optional<Reply> BusClient::Read(uint8_t id, uint16_t address, uint16_t length) {
  const uint8_t ids[] = {id};
  return Collect(dxl::Read(id, address, length), ids, length)[0];
}

std::optional<Reply> BusClient::Write(uint8_t id, uint16_t address, std::span<const uint8_t> data) {
  const uint8_t ids[] = {id};
  return Collect(dxl::Write(id, address, data), ids, 0)[0];
}

bool BusClient::Reboot(uint8_t id) {
  const uint8_t ids[] = {id};
  return Collect(dxl::Reboot(id), ids, 0)[0].has_value();
}

bool BusClient::SyncWrite(uint16_t address, uint16_t length,
                          std::span<const dxl::SyncWriteEntry> entries) {
  if (entries.empty()) return true;
  if (!bus_.IsOpen()) {
    port_lost_ = true;
    return false;
  }
  if (!DrainIfDirty()) return false;
  ++counters_.transactions;
  const dxl::Bytes request = dxl::SyncWrite(address, length, entries);
  NoteRequest(request.size());
  if (bus_.Send(request) == IoStatus::kPortLost) {
    ++counters_.port_errors;
    port_lost_ = true;
    return false;
  }
  return true;
}

std::vector<std::optional<Reply>> BusClient::SyncRead(uint16_t address, uint16_t length,
                                                      std::span<const uint8_t> ids) {
  return Collect(dxl::SyncRead(address, length, ids), ids, length);
}

}  // namespace hexapod::servo
