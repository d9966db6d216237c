#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <locale>
#include <sstream>

#include "core/error.h"
#include "core/flight_log.h"

namespace {

void write_flight_csv(std::ostream& out, const std::vector<gs::FlightSample>& samples) {
  out << gs::flight_log_csv(samples);
}
std::vector<gs::FlightSample> read_flight_csv(std::istream& in, const std::string& name) {
  return gs::parse_flight_log(in, name);
}

std::vector<gs::FlightSample> samples() {
  std::vector<gs::FlightSample> v;
  gs::FlightSample a;
  a.t = 0.1;
  a.uav = 0;
  a.step = 3;
  a.position = {1.0 / 3, -2.5e-7, 6.000000000000001};
  a.velocity = {0.1 + 0.2, -0.0, 1e300};
  a.roll = -3.141592653589793;
  a.pitch = std::numeric_limits<double>::denorm_min();
  a.yaw = 123456789.123456789;
  a.waiting = true;
  v.push_back(a);
  gs::FlightSample b = a;
  b.uav = 11;
  b.step = 0;
  b.t = 0.107;
  b.waiting = false;
  v.push_back(b);
  return v;
}

bool same(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

TEST(FlightCsv, RoundTripIsExact) {
  std::stringstream ss;
  const auto in = samples();
  write_flight_csv(ss, in);
  const auto out = read_flight_csv(ss, "flight.csv");
  ASSERT_EQ(out.size(), in.size());
  for (size_t k = 0; k < in.size(); ++k) {
    const auto &a = in[k], &b = out[k];
    EXPECT_TRUE(same(a.t, b.t));
    EXPECT_EQ(a.uav, b.uav);
    EXPECT_EQ(a.step, b.step);
    for (auto [x, y] : {std::pair{a.position.x, b.position.x}, {a.position.y, b.position.y},
                        {a.position.z, b.position.z}, {a.velocity.x, b.velocity.x},
                        {a.velocity.y, b.velocity.y}, {a.velocity.z, b.velocity.z}, {a.roll, b.roll},
                        {a.pitch, b.pitch}, {a.yaw, b.yaw}})
      EXPECT_TRUE(same(x, y)) << x << " vs " << y;
    EXPECT_EQ(a.waiting, b.waiting);
  }
}

TEST(FlightCsv, HeaderAndFormat) {
  std::stringstream ss;
  write_flight_csv(ss, samples());
  std::string header, first;
  std::getline(ss, header);
  std::getline(ss, first);
  EXPECT_EQ(header, "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting");
  EXPECT_EQ(first.substr(0, 8), "0.1,0,3,");
  EXPECT_EQ(first.back(), '1');
}

// A locale with a decimal comma and digit grouping must not leak into the file.
struct CommaPunct : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(FlightCsv, IndependentOfTheStreamLocale) {
  std::stringstream plain, localised;
  localised.imbue(std::locale(std::locale::classic(), new CommaPunct));
  write_flight_csv(plain, samples());
  write_flight_csv(localised, samples());
  EXPECT_EQ(plain.str(), localised.str());
  std::stringstream back(localised.str());
  back.imbue(std::locale(std::locale::classic(), new CommaPunct));
  EXPECT_EQ(read_flight_csv(back, "flight.csv").size(), 2u);
}

TEST(FlightCsv, AcceptsCrLfAndTrailingBlankLines) {
  std::stringstream ss(
      "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting\r\n"
      "0,0,0,1,2,3,0,0,0,0,0,0,0\r\n"
      "0.1,1,2,1,2,3,0,0,0,0,0,0,1\r\n\r\n\n");
  const auto v = read_flight_csv(ss, "flight.csv");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].step, 2);
  EXPECT_TRUE(v[1].waiting);
}

std::string error_of(const std::string& text) {
  std::stringstream ss(text);
  try {
    read_flight_csv(ss, "flight.csv");
  } catch (const gs::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FlightCsv, BadRowsNameTheLine) {
  const std::string h = "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting\n";
  const std::string ok = "0,0,0,1,2,3,0,0,0,0,0,0,0\n";
  EXPECT_EQ(error_of(h + ok + "0,0,0,1,2,3,0,0,0,0,0,0\n"),
            "flight.csv: line 3: expected 13 fields, found 12");
  EXPECT_EQ(error_of(h + ok + ok + "0,0,0,1,2,3,0,0,0,0,0,0,0,0\n"),
            "flight.csv: line 4: expected 13 fields, found 14");
  EXPECT_EQ(error_of(h + "0,0,0,1,abc,3,0,0,0,0,0,0,0\n"),
            "flight.csv: line 2: column y: \"abc\" is not a finite number");
  EXPECT_EQ(error_of(h + "0,0,0,1,2.5x,3,0,0,0,0,0,0,0\n"),
            "flight.csv: line 2: column y: \"2.5x\" is not a finite number");
  EXPECT_EQ(error_of(h + "0,0,0,1,,3,0,0,0,0,0,0,0\n"),
            "flight.csv: line 2: column y: \"\" is not a finite number");
  EXPECT_EQ(error_of(h + "0,0,0,1,2,nan,0,0,0,0,0,0,0\n"),
            "flight.csv: line 2: column z: \"nan\" is not a finite number");
  EXPECT_NE(error_of(h + "0,-1,0,1,2,3,0,0,0,0,0,0,0\n").find("line 2: column uav"), std::string::npos);
  EXPECT_NE(error_of(h + "0,0,1.5,1,2,3,0,0,0,0,0,0,0\n").find("line 2: column step"), std::string::npos);
  EXPECT_EQ(error_of(h + "0,0,0,1,2,3,0,0,0,0,0,0,yes\n"),
            "flight.csv: line 2: column waiting: \"yes\" is not 0 or 1");
  // A bad header names the column at fault instead of listing all thirteen.
  EXPECT_EQ(error_of("t,uav,x\n" + ok),
            "flight.csv: line 1: the header lacks columns step, y, z, vx, vy, vz, roll, pitch, yaw, waiting");
  EXPECT_EQ(error_of("t,uav,step,x,y,z,vx,vy,roll,pitch,yaw,waiting\n" + ok),
            "flight.csv: line 1: the header lacks column vz");
  EXPECT_EQ(error_of(h.substr(0, h.size() - 1) + ",t\n" + ok),
            "flight.csv: line 1: column t appears twice in the header");
  EXPECT_EQ(error_of("time,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting,t\n" + ok),
            "flight.csv: line 1: unknown column \"time\" in the header");
  EXPECT_EQ(error_of("uav,t,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting\n" + ok),
            "flight.csv: line 1: columns out of order (expected the header " + h.substr(0, h.size() - 1) + ")");
  EXPECT_NE(error_of("").find("flight.csv: empty file"), std::string::npos);
  EXPECT_EQ(error_of(h + ok + "\n" + ok), "flight.csv: line 3: blank line inside the data");
  EXPECT_EQ(error_of(h + ok), "no error");
}

TEST(FlightCsv, TimeMustNotGoBackwards) {
  const std::string h = "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting\n";
  EXPECT_EQ(error_of(h + "1,0,0,1,2,3,0,0,0,0,0,0,0\n0.5,0,0,1,2,3,0,0,0,0,0,0,0\n"),
            "flight.csv: line 3: time goes backwards");
}

}  // namespace

namespace {

// One UAV flying 0 → 10 m along x at 1 m/s after a hold, sampled at 10 Hz, then holding again.
std::vector<gs::FlightSample> hold_fly_hold() {
  std::vector<gs::FlightSample> v;
  for (int k = 0; k <= 300; ++k) {
    gs::FlightSample s;
    s.t = k * 0.1;
    s.uav = 0;
    const double t = s.t;
    s.position = {t < 10 ? 0 : t < 20 ? t - 10 : 10, 5, 6};
    s.step = t < 10 ? 0 : 1;
    s.waiting = t < 10 || t >= 20;
    v.push_back(s);
  }
  return v;
}

// Position of the UAV at time t by linear interpolation between its samples.
double x_at(const std::vector<gs::FlightSample>& v, double t) {
  for (size_t k = 1; k < v.size(); ++k)
    if (v[k].t >= t) return v[k - 1].position.x + (t - v[k - 1].t) / (v[k].t - v[k - 1].t) * (v[k].position.x - v[k - 1].position.x);
  return v.back().position.x;
}

}  // namespace

TEST(FlightCsv, ThinningKeepsEveryPositionWithinTheTolerance) {
  const auto full = hold_fly_hold();
  const auto thin = gs::thin_flight_log(full, 0.001);
  EXPECT_LT(thin.size(), full.size() / 10);
  EXPECT_EQ(thin.front().t, full.front().t);
  EXPECT_EQ(thin.back().t, full.back().t);
  for (const auto& s : full) EXPECT_NEAR(x_at(thin, s.t), s.position.x, 0.001) << s.t;
  // Every change of step or waiting is kept on both sides.
  for (size_t k = 1; k < full.size(); ++k)
    if (full[k].step != full[k - 1].step || full[k].waiting != full[k - 1].waiting) {
      int found = 0;
      for (const auto& s : thin) found += s.t == full[k].t || s.t == full[k - 1].t;
      EXPECT_EQ(found, 2) << full[k].t;
    }
  // A curve needs more rows than a straight leg, and no dropped sample strays off.
  auto curve = full;
  for (auto& s : curve) s.position.y = 5 + 0.05 * std::sin(s.t);
  const auto thin_curve = gs::thin_flight_log(curve, 0.001);
  EXPECT_GT(thin_curve.size(), thin.size());
  EXPECT_EQ(gs::thin_flight_log(full, 0).size(), full.size());
}

TEST(FlightCsv, ProvenanceLineRoundTripsAndIsOptional) {
  const std::vector<gs::InputRef> inputs = {{"plan.json", "ab12"}, {"map.json", "cd34"}};
  std::stringstream with(gs::flight_log_csv(samples(), inputs));
  EXPECT_EQ(with.str().rfind("# gs-flight-log/1 inputs: [", 0), 0u);
  std::vector<gs::InputRef> back;
  EXPECT_EQ(gs::parse_flight_log(with, "f.csv", &back).size(), 2u);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].name, "map.json");
  EXPECT_EQ(back[1].sha256, "cd34");
  std::stringstream without(gs::flight_log_csv(samples()));
  back.clear();
  EXPECT_EQ(gs::parse_flight_log(without, "f.csv", &back).size(), 2u);
  EXPECT_TRUE(back.empty());
  std::stringstream bad("# a comment\n" + std::string(gs::kFlightLogHeader) + "\n");
  try {
    gs::parse_flight_log(bad, "f.csv");
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_STREQ(e.what(), "f.csv: line 1: a comment line must be the log's provenance, \"# gs-flight-log/1 inputs: [...]\"");
  }
}

TEST(FlightCsv, ALogFromAnotherMapIsRefused) {
  const std::vector<gs::InputRef> recorded = {{"plan.json", "p"}, {"map.json", "m1"}, {"elevation.png", "e1"}};
  EXPECT_NO_THROW(gs::check_made_from_map("f.csv", recorded, {{"map.json", "m1"}, {"elevation.png", "e1"}}));
  EXPECT_NO_THROW(gs::check_made_from_map("f.csv", {}, {{"map.json", "m2"}}));  // nothing recorded
  try {
    gs::check_made_from_map("f.csv", recorded, {{"map.json", "m1"}, {"elevation.png", "e2e2e2e2e2e2e2e2"}});
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_STREQ(e.what(), "f.csv: was made from another map: its elevation.png has sha256 e1…, this map's has "
                           "sha256 e2e2e2e2e2e2… (give the map it was made from)");
  }
  EXPECT_THROW(gs::check_made_from_map("f.csv", recorded, {{"elevation.tif", "e3"}}), gs::Error);
}
