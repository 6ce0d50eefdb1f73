// Amplitudes (src/common/amplitude.hpp) against their closed forms: values and the integral
// (the displacement of a motion whose velocity follows the amplitude) of ramp, smooth_step,
// sine and table, the integral checked against a fine trapezoid sum of the values (1e-9), and the
// table's input errors.
#include <gtest/gtest.h>

#include <cmath>

#include "app/constraints.hpp"
#include "common/amplitude.hpp"
#include "common/error.hpp"
#include "input/json_tree.hpp"

namespace {

using grip::Amplitude;

double trapezoid(const Amplitude& a, double t, int n = 200000) {
  double s = 0, h = t / n;
  for (int i = 0; i < n; ++i) s += 0.5 * (a(i * h) + a((i + 1) * h)) * h;
  return s;
}

Amplitude table(std::vector<double> t, std::vector<double> v) {
  Amplitude a;
  a.type = Amplitude::Type::Table;
  a.times = std::move(t);
  a.values = std::move(v);
  return a;
}

TEST(Amplitude, TableIsPiecewiseLinearAndHeldOutside) {
  const Amplitude a = table({0.01, 0.02, 0.04}, {0.5, 2.0, -1.0});
  EXPECT_DOUBLE_EQ(a(0.0), 0.5);
  EXPECT_DOUBLE_EQ(a(0.01), 0.5);
  EXPECT_DOUBLE_EQ(a(0.015), 1.25);
  EXPECT_DOUBLE_EQ(a(0.02), 2.0);
  EXPECT_NEAR(a(0.03), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(a(0.04), -1.0);
  EXPECT_DOUBLE_EQ(a(1.0), -1.0);
}

TEST(Amplitude, IntegralsMatchTheTrapezoidSumOfTheValues) {
  std::vector<Amplitude> as;
  Amplitude r;
  r.type = Amplitude::Type::Ramp, r.start = 0.01, r.end = 0.03;
  as.push_back(r);
  r.type = Amplitude::Type::SmoothStep;
  as.push_back(r);
  Amplitude s;
  s.type = Amplitude::Type::Sine, s.start = 0.005, s.frequency = 60;
  as.push_back(s);
  as.push_back(table({0.01, 0.02, 0.04}, {0.5, 2.0, -1.0}));
  as.push_back(table({0.0, 0.01, 0.011, 0.03}, {0.0, 1.0, 1.0, 0.0}));  // a velocity bump
  for (size_t k = 0; k < as.size(); ++k)
    for (double t : {0.004, 0.0105, 0.015, 0.025, 0.035, 0.05})
      EXPECT_NEAR(as[k].integral(t), trapezoid(as[k], t), 1e-9) << "amplitude " << k << ", t " << t;
  // the bump moves by its area and then stays
  EXPECT_NEAR(as.back().integral(0.05), 0.5 * 0.01 + 0.001 + 0.5 * 0.019, 1e-15);
}

TEST(Amplitude, TableInputErrors) {
  auto err = [](const char* json) {
    try {
      grip::amplitude_from(grip::Json::parse(json), "scene.loads.p.amplitude");
    } catch (const grip::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const char* base = R"("type": "table", "start": 0.0, "end": 0.0, "frequency": 0.0)";
  EXPECT_EQ(err((std::string("{") + base + R"(, "times": [0, 1]})").c_str()),
            "scene.loads.p.amplitude.values: required for a table amplitude");
  EXPECT_EQ(err((std::string("{") + base + R"(, "times": [0, 1], "values": [1]})").c_str()),
            "scene.loads.p.amplitude.values: 1 values for 2 times (one value per time)");
  EXPECT_EQ(err((std::string("{") + base + R"(, "times": [0], "values": [1]})").c_str()),
            "scene.loads.p.amplitude.times: a table amplitude needs at least 2 points (got 1)");
  EXPECT_EQ(
      err((std::string("{") + base + R"(, "times": [0, 2, 1], "values": [1, 2, 3]})").c_str()),
      "scene.loads.p.amplitude.times: must increase (times[2] = 1 after 2)");
  EXPECT_EQ(err((std::string("{") + base + R"(, "times": [0, 1], "values": [1, 2]})").c_str()), "");
}

}  // namespace
