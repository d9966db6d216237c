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

std::string flight_log_csv(const std::vector<FlightSample>& samples, const std::vector<InputRef>& inputs) {
  std::string out;
  if (!inputs.empty()) {
    Json list = Json::array();
    for (const auto& in : inputs) list.push_back({{"name", in.name}, {"sha256", in.sha256}});
    out = kFlightLogProvenance + list.dump() + "\n";
  }
  out += std::string(kFlightLogHeader) + "\n";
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

// The provenance line: a JSON array of {"name", "sha256"} after kFlightLogProvenance.
std::vector<InputRef> parse_provenance(const std::string& line, const std::string& name) {
  const std::string where = name + ": line 1";
  const std::string prefix = kFlightLogProvenance;
  if (line.rfind(prefix, 0) != 0)
    throw Error(where, "a comment line must be the log's provenance, \"" + prefix + "[...]\"");
  Json list;
  try {
    list = Json::parse(line.substr(prefix.size()));
  } catch (const Json::exception&) {
    throw Error(where, "the provenance is not a JSON array of inputs");
  }
  std::vector<InputRef> out;
  if (!list.is_array()) throw Error(where, "the provenance is not a JSON array of inputs");
  for (const auto& item : list) {
    if (!item.is_object() || item.size() != 2 || !item.contains("name") || !item.contains("sha256") ||
        !item["name"].is_string() || !item["sha256"].is_string())
      throw Error(where, "each input of the provenance must be {\"name\": ..., \"sha256\": ...}");
    out.push_back({item["name"].get<std::string>(), item["sha256"].get<std::string>()});
  }
  return out;
}

std::vector<FlightSample> parse_flight_log(std::istream& in, const std::string& name, std::vector<InputRef>* inputs,
                                           const ProgressSink& progress, size_t size) {
  std::string line;
  if (!std::getline(in, line)) throw Error(name, "empty file (expected the header " + std::string(kFlightLogHeader) + ")");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  size_t number = 1, blank = 0, bytes = line.size() + 1;
  if (!line.empty() && line[0] == '#') {
    std::vector<InputRef> recorded = parse_provenance(line, name);
    if (inputs) *inputs = std::move(recorded);
    if (!std::getline(in, line)) throw Error(name, "no header after the provenance line");
    bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    number = 2;
  }
  if (line != kFlightLogHeader) throw Error(name, "line " + std::to_string(number) + ": " + header_problem(line));
  std::vector<FlightSample> samples;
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

std::vector<FlightSample> read_flight_log(const std::string& path, std::vector<InputRef>* inputs,
                                          const ProgressSink& progress) {
  std::ifstream in = open_input_file(path);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return parse_flight_log(in, path, inputs, progress, ec ? 0 : static_cast<size_t>(size));
}

std::vector<FlightSample> thin_flight_log(const std::vector<FlightSample>& samples, double tolerance, size_t max_gap) {
  if (!(tolerance > 0) || samples.empty()) return samples;
  int most = -1;
  for (const auto& s : samples) most = std::max(most, s.uav);
  // Indices into `samples`, per UAV, in time order.
  std::vector<std::vector<size_t>> rows(static_cast<size_t>(most + 1));
  for (size_t i = 0; i < samples.size(); ++i) rows[static_cast<size_t>(samples[i].uav)].push_back(i);
  std::vector<char> keep(samples.size(), 0);
  const double tol2 = tolerance * tolerance;
  auto off_line = [&](const FlightSample& a, const FlightSample& b, const FlightSample& m) {
    const double span = b.t - a.t;
    const double f = span > 0 ? (m.t - a.t) / span : 0;
    const double dx = a.position.x + f * (b.position.x - a.position.x) - m.position.x;
    const double dy = a.position.y + f * (b.position.y - a.position.y) - m.position.y;
    const double dz = a.position.z + f * (b.position.z - a.position.z) - m.position.z;
    return dx * dx + dy * dy + dz * dz > tol2;
  };
  for (const auto& r : rows) {
    if (r.empty()) continue;
    keep[r.front()] = keep[r.back()] = 1;
    for (size_t k = 1; k < r.size(); ++k) {
      const FlightSample &prev = samples[r[k - 1]], &cur = samples[r[k]];
      if (prev.step != cur.step || prev.waiting != cur.waiting) keep[r[k - 1]] = keep[r[k]] = 1;
    }
    // Greedy: from the last kept sample, reach as far as every sample in between stays on the line.
    size_t anchor = 0;
    for (size_t k = 1; k < r.size(); ++k) {
      bool fits = !keep[r[k - 1]] || k - 1 == anchor;
      if (fits && k - anchor <= max_gap) {
        for (size_t m = anchor + 1; m < k && fits; ++m) fits = !off_line(samples[r[anchor]], samples[r[k]], samples[r[m]]);
      } else {
        fits = false;
      }
      if (!fits) {
        // The sample before k ends the segment (a change point already kept ends it too).
        keep[r[k - 1]] = 1;
        anchor = k - 1;
      }
    }
  }
  std::vector<FlightSample> out;
  for (size_t i = 0; i < samples.size(); ++i)
    if (keep[i]) out.push_back(samples[i]);
  return out;
}

std::vector<std::vector<FlightSample>> trajectories(const std::vector<FlightSample>& samples) {
  int most = -1;
  for (const auto& s : samples) most = std::max(most, s.uav);
  std::vector<std::vector<FlightSample>> out(static_cast<size_t>(most + 1));
  for (const auto& s : samples) out[static_cast<size_t>(s.uav)].push_back(s);
  return out;
}

}  // namespace gs
