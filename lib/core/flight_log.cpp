#include "core/flight_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>

#include "core/error.h"
#include "core/input.h"

namespace gs {
namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

double parse_number(const std::string& field, const std::string& where, const char* column) {
  double v = 0;
  auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  if (r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(v))
    throw Error(where, std::string("column ") + column + ": \"" + field + "\" is not a finite number");
  return v;
}

constexpr const char* columns[] = {"t", "uav", "step", "x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "waiting"};

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

// What is wrong with a header that is not kFlightLogHeader, naming the columns at fault: a log
// with one column dropped or renamed should not make the user compare thirteen names by eye.
std::string header_problem(const std::string& line) {
  const std::vector<std::string> found = split_fields(line);
  std::string missing;
  size_t n_missing = 0;
  for (const char* c : columns)
    if (std::find(found.begin(), found.end(), c) == found.end()) missing += (n_missing++ ? ", " : "") + std::string(c);
  if (n_missing > 0) return "the header lacks column" + std::string(n_missing > 1 ? "s " : " ") + missing;
  for (const std::string& f : found) {
    if (std::find(std::begin(columns), std::end(columns), f) == std::end(columns))
      return "unknown column \"" + f + "\" in the header";
    if (std::count(found.begin(), found.end(), f) > 1) return "column " + f + " appears twice in the header";
  }
  return "columns out of order (expected the header " + std::string(kFlightLogHeader) + ")";
}

}  // namespace

std::string flight_log_csv(const std::vector<FlightSample>& samples) {
  std::string out = std::string(kFlightLogHeader) + "\n";
  out.reserve(samples.size() * 120);
  for (const auto& s : samples) {
    append_number(out, s.t);
    out += ',' + std::to_string(s.uav) + ',' + std::to_string(s.step);
    for (double v : {s.position.x, s.position.y, s.position.z, s.velocity.x, s.velocity.y, s.velocity.z, s.roll,
                     s.pitch, s.yaw}) {
      out += ',';
      append_number(out, v);
    }
    out += s.waiting ? ",1\n" : ",0\n";
  }
  return out;
}

std::vector<FlightSample> parse_flight_log(std::istream& in, const std::string& name, const ProgressSink& progress,
                                           size_t size) {
  std::string line;
  if (!std::getline(in, line)) throw Error(name, "empty file (expected the header " + std::string(kFlightLogHeader) + ")");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kFlightLogHeader) throw Error(name, "line 1: " + header_problem(line));
  std::vector<FlightSample> samples;
  size_t number = 1, blank = 0, bytes = line.size() + 1;
  while (std::getline(in, line)) {
    ++number;
    bytes += line.size() + 1;
    if (progress && number % 65536 == 0) report_progress(progress, bytes, size);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (blank == 0) blank = number;
      continue;
    }
    const std::string where = name + ": line " + std::to_string(number);
    // Blank lines may end a file, but one inside the data means rows were lost or merged.
    if (blank != 0) throw Error(name + ": line " + std::to_string(blank), "blank line inside the data");
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != 13)
      throw Error(where, "expected 13 fields, found " + std::to_string(fields.size()));
    double v[13];
    for (int i = 0; i < 12; ++i) v[i] = parse_number(fields[i], where, columns[i]);
    if (fields[12] != "0" && fields[12] != "1")
      throw Error(where, "column waiting: \"" + fields[12] + "\" is not 0 or 1");
    v[12] = fields[12] == "1" ? 1 : 0;
    FlightSample s;
    s.t = v[0];
    if (v[1] < 0 || v[1] != std::floor(v[1]) || v[1] > 1e6) throw Error(where, "column uav: not a UAV index");
    if (v[2] < 0 || v[2] != std::floor(v[2]) || v[2] > 1e9) throw Error(where, "column step: not a step index");
    s.uav = static_cast<int>(v[1]);
    s.step = static_cast<int>(v[2]);
    s.position = {v[3], v[4], v[5]};
    s.velocity = {v[6], v[7], v[8]};
    s.roll = v[9];
    s.pitch = v[10];
    s.yaw = v[11];
    s.waiting = v[12] == 1;
    if (!samples.empty() && s.t < samples.back().t) throw Error(where, "time goes backwards");
    samples.push_back(s);
  }
  if (samples.empty()) throw Error(name, "no samples");
  return samples;
}

std::vector<FlightSample> read_flight_log(const std::string& path, const ProgressSink& progress) {
  std::ifstream in = open_input_file(path);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return parse_flight_log(in, path, progress, ec ? 0 : static_cast<size_t>(size));
}

std::vector<std::vector<FlightSample>> trajectories(const std::vector<FlightSample>& samples) {
  int most = -1;
  for (const auto& s : samples) most = std::max(most, s.uav);
  std::vector<std::vector<FlightSample>> out(static_cast<size_t>(most + 1));
  for (const auto& s : samples) out[static_cast<size_t>(s.uav)].push_back(s);
  return out;
}

}  // namespace gs
