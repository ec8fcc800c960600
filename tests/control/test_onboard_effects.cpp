// The on-board effects of configs/disturbances/onboard.yaml, each checked for the effect it
// claims: bias random walk variance, vibration spectrum, actuation delay, rotor time constant;
// bad input and determinism.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <fstream>
#include <vector>

#include "core/errors.h"
#include "core/flatness.h"
#include "core/robot_model.h"
#include "sim/imu_errors.h"
#include "sim/quadrotor_simulator.h"

using namespace morphplan;

namespace {

Eigen::Vector4d hoverThrusts(const RobotModel& robot, double r) {
  const MassProperties mp = robot.massProperties(r);
  return robot.allocation(r, mp.com).inverse() * Eigen::Vector4d(mp.mass * kGravity, 0, 0, 0);
}

// Power of a sampled sequence at frequency f (plain DFT, Hann window), per unit length.
double powerAt(const std::vector<double>& x, double f, double dt) {
  std::complex<double> s = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * M_PI * static_cast<double>(k) / n);
    s += w * x[k] * std::polar(1.0, -2.0 * M_PI * f * dt * static_cast<double>(k));
  }
  return std::norm(s) / n;
}

// Welch estimate of the spectrum on a 1 Hz grid [0, fMax): segments of 1 s averaged.
std::vector<double> spectrum(const std::vector<double>& x, double dt, int fMax) {
  const std::size_t seg = static_cast<std::size_t>(std::lround(1.0 / dt));
  std::vector<double> p(static_cast<std::size_t>(fMax), 0.0);
  for (std::size_t s = 0; s + seg <= x.size(); s += seg) {
    const std::vector<double> part(x.begin() + static_cast<long>(s), x.begin() + static_cast<long>(s + seg));
    for (int f = 0; f < fMax; ++f) p[static_cast<std::size_t>(f)] += powerAt(part, f, dt);
  }
  return p;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = std::string(MORPHPLAN_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& yaml) {
  try {
    loadDisturbances(writeFile("onboard_bad.yaml", yaml));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OnboardEffects, BiasRandomWalkVarianceGrowsLinearlyAtTheStatedDensity) {
  DisturbanceSettings d;
  d.accelBiasEnabled = true;
  d.accelBiasInitial = Eigen::Vector3d(0.04, -0.03, 0.05);
  d.accelBiasRandomWalk = 0.02;  // m/s^2 per sqrt(s)
  const double dt = 0.001;
  const std::vector<int> checkSteps = {250, 1000, 2000};
  std::vector<double> sumSq(checkSteps.size(), 0.0), sum(checkSteps.size(), 0.0);
  const int seeds = 400;
  for (int seed = 1; seed <= seeds; ++seed) {
    ImuErrors imu(d, 389.0, dt, static_cast<std::uint64_t>(seed));
    EXPECT_EQ(imu.bias(), d.accelBiasInitial);
    for (int k = 1, c = 0; k <= checkSteps.back(); ++k) {
      imu.step();
      if (k == checkSteps[static_cast<std::size_t>(c)]) {
        const Eigen::Vector3d e = imu.bias() - d.accelBiasInitial;
        sumSq[static_cast<std::size_t>(c)] += e.squaredNorm();
        sum[static_cast<std::size_t>(c)] += e.sum();
        ++c;
      }
    }
  }
  const double n = 3.0 * seeds;  // axes are independent samples
  for (std::size_t c = 0; c < checkSteps.size(); ++c) {
    const double t = checkSteps[c] * dt;
    const double expected = d.accelBiasRandomWalk * d.accelBiasRandomWalk * t;
    // Sample variance of 1200 normal draws: relative std sqrt(2 / 1200) = 4 %; 15 % is 3.7 sigma.
    EXPECT_NEAR(sumSq[c] / n / expected, 1.0, 0.15) << "t = " << t;
    EXPECT_NEAR(sum[c] / n, 0.0, 4.0 * std::sqrt(expected / n)) << "t = " << t;
  }
}

TEST(OnboardEffects, BiasReachesTheAccelerometerReadingNotTheDynamics) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings d;
  d.accelBiasEnabled = true;
  d.accelBiasInitial = Eigen::Vector3d(0.3, -0.2, 0.5);
  QuadrotorSimulator biased(robot, d), clean(robot, DisturbanceSettings{});
  VehicleState s;
  s.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const double r = robot->maxRadius();
  for (QuadrotorSimulator* sim : {&biased, &clean}) {
    sim->reset(s, r, hoverThrusts(*robot, r));
    sim->setRotorCommand(hoverThrusts(*robot, r));
    for (int i = 0; i < 300; ++i) sim->step();
  }
  EXPECT_EQ(biased.state().p, clean.state().p);  // the true motion is untouched
  const Eigen::Vector3d diff = biased.measure().measuredAcceleration - clean.measure().measuredAcceleration;
  // The body-frame bias, seen in the world frame through the attitude.
  EXPECT_LT((diff - biased.state().q * d.accelBiasInitial).norm(), 1e-12);
  EXPECT_GT((diff - d.accelBiasInitial).norm(), 0.05);  // not added in the world frame
}

TEST(OnboardEffects, VibrationSpectrumPeaksAtTheConfiguredFrequency) {
  DisturbanceSettings d;
  d.vibrationEnabled = true;
  d.vibrationFrequency = 250.0;
  d.vibrationBandwidth = 20.0;
  d.vibrationAccelStd = 3.0;
  d.vibrationGyroStd = 0.01;
  const double dt = 0.001;
  ImuErrors imu(d, 389.0, dt, 7);
  EXPECT_DOUBLE_EQ(imu.vibrationFrequency(), 250.0);
  std::vector<double> ax, gz;
  double sq = 0.0;
  for (int k = 0; k < 16000; ++k) {
    imu.step();
    ax.push_back(imu.rawAccelerometerVibration().x());
    gz.push_back(imu.rawGyroVibration().z());
    sq += imu.rawAccelerometerVibration().squaredNorm();
  }
  // Stationary standard deviation as configured (16 s of a 20 Hz wide band: ~300 independent
  // samples per axis, ~2.5 % relative error on the std).
  EXPECT_NEAR(std::sqrt(sq / (3.0 * 16000)) / d.vibrationAccelStd, 1.0, 0.08);
  for (const std::vector<double>* x : {&ax, &gz}) {
    const std::vector<double> p = spectrum(*x, dt, 500);
    // The peak of the spectrum smoothed over +-5 Hz (16 segments x 11 bins: ~8 % scatter).
    std::vector<double> smooth(p.size(), 0.0);
    for (std::size_t f = 5; f + 5 < p.size(); ++f)
      for (std::size_t j = f - 5; j <= f + 5; ++j) smooth[f] += p[j];
    const auto peak = std::max_element(smooth.begin(), smooth.end()) - smooth.begin();
    EXPECT_NEAR(static_cast<double>(peak), 250.0, 5.0);
    // Outside the band the power falls as a fourth-order band-pass's does (a second-order one
    // would leave ~3e-3 at 100 Hz and ~1e-2 at 450 Hz).
    EXPECT_LT(p[100], 1e-4 * p[250]);
    EXPECT_LT(p[450], 1e-3 * p[250]);
  }
}

TEST(OnboardEffects, VibrationDefaultsToTheHoverRotorFrequencyAndTheLowPassCutsIt) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  // Independently: per-rotor hover thrust m g / 4 = k_t Omega^2, Omega in rpm.
  const double m = robot->massProperties(robot->maxRadius()).mass;
  const double f0 = std::sqrt(m * 9.81 / 4.0 / robot->actuators().thrustCoefficient) / 60.0;
  const DisturbanceSettings d =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/onboard.yaml");
  QuadrotorSimulator sim(robot, d);
  EXPECT_NEAR(sim.imuErrors().vibrationFrequency(), f0, 1e-9);
  EXPECT_NEAR(f0, 389.2, 0.1);  // the figure docs/CONTROL.md derives
  // The 30 Hz second-order low-pass passes (fc / f0)^2 of the raw line, ~0.6 %.
  ImuErrors imu(d, f0, 0.001, 3);
  double raw = 0.0, filtered = 0.0;
  for (int k = 0; k < 20000; ++k) {
    imu.step();
    raw += imu.rawAccelerometerVibration().squaredNorm();
    filtered += (imu.accelerometerError() - imu.bias()).squaredNorm();
  }
  const double ratio = std::sqrt(filtered / raw);
  const Biquad lp = Biquad::lowPass(d.accelLowpass, 1000.0);
  // What passes is the line itself (the band spans 349-429 Hz, where the gain varies by ~2x),
  // not leakage from far below it.
  EXPECT_NEAR(ratio / lp.gainAt(f0), 1.0, 0.3) << "ratio " << ratio << ", gain at f0 " << lp.gainAt(f0);
  EXPECT_LT(ratio, 0.005);
  EXPECT_NEAR(std::sqrt(raw / (3.0 * 20000)), d.vibrationAccelStd, 0.1 * d.vibrationAccelStd);
}

TEST(OnboardEffects, ActuationDelayShiftsTheAppliedThrustByExactlyOnePeriod) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings delayed;
  delayed.actuationDelay = 0.01;
  QuadrotorSimulator a(robot, DisturbanceSettings{}), b(robot, delayed);
  const double r = robot->maxRadius();
  const Eigen::Vector4d hover = hoverThrusts(*robot, r);
  a.reset(VehicleState{}, r, hover);
  b.reset(VehicleState{}, r, hover);
  std::vector<Eigen::Vector4d> ta, tb, ca, cb;
  for (int k = 0; k < 300; ++k) {
    if (k % 10 == 0) {  // a new command every 10 ms, as the 100 Hz controllers give them
      const Eigen::Vector4d c = hover.cwiseProduct(
          Eigen::Vector4d(1.0 + 0.2 * std::sin(0.3 * k), 1.0, 1.0 - 0.1 * std::cos(0.2 * k), 1.05));
      a.setRotorCommand(c);
      b.setRotorCommand(c);
    }
    a.step();
    b.step();
    ta.push_back(a.rotorThrusts());
    tb.push_back(b.rotorThrusts());
    ca.push_back(a.appliedRotorCommand());
    cb.push_back(b.appliedRotorCommand());
  }
  for (int k = 0; k < 10; ++k) EXPECT_EQ(tb[static_cast<std::size_t>(k)], hover) << k;  // nothing yet
  for (std::size_t k = 0; k + 10 < ta.size(); ++k) {
    EXPECT_EQ(cb[k + 10], ca[k]) << k;
    EXPECT_EQ(tb[k + 10], ta[k]) << k;  // same rotor trajectory, 10 steps = 0.01 s later
  }
  EXPECT_GT((a.state().p - b.state().p).norm(), 1e-6);  // and so a different flight
}

TEST(OnboardEffects, TimeConstantScaleSetsTheRotorStepResponse) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const double tau = robot->actuators().motorTimeConstant;
  for (double scale : {1.0, 1.3, 2.0}) {
    DisturbanceSettings d;
    d.rotorTimeConstantScale = scale;
    QuadrotorSimulator sim(robot, d);
    const double r = robot->maxRadius();
    const Eigen::Vector4d lo = Eigen::Vector4d::Constant(1.0), hi = Eigen::Vector4d::Constant(5.0);
    sim.reset(VehicleState{}, r, lo);
    sim.setRotorCommand(hi);
    const long steps = std::lround(scale * tau / sim.dt());
    for (long i = 0; i < steps; ++i) sim.step();
    // After one (true) time constant, e^-1 of the step remains.
    const double remaining = (hi(0) - sim.rotorThrusts()(0)) / (hi(0) - lo(0));
    EXPECT_NEAR(remaining, std::exp(-1.0), 1e-4) << "scale " << scale;
  }
}

TEST(OnboardEffects, SameSeedSameReadingsOtherSeedOtherReadings) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const DisturbanceSettings d =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/onboard.yaml");
  auto run = [&](std::uint64_t seed) {
    QuadrotorSimulator sim(robot, d, 0.001, seed);
    const double r = robot->maxRadius();
    sim.reset(VehicleState{}, r, hoverThrusts(*robot, r));
    std::vector<double> out;
    for (int i = 0; i < 400; ++i) {
      if (i % 10 == 0) {
        sim.setRotorCommand(hoverThrusts(*robot, r));
        const ControllerInput in = sim.measure();
        out.insert(out.end(), in.measuredAcceleration.data(), in.measuredAcceleration.data() + 3);
        out.insert(out.end(), in.state.omega.data(), in.state.omega.data() + 3);
        out.insert(out.end(), in.measuredAngularAcceleration.data(),
                   in.measuredAngularAcceleration.data() + 3);
      }
      sim.step();
    }
    return out;
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(OnboardEffects, OffByDefaultAndBadInputNamesTheKey) {
  const DisturbanceSettings none;
  const DisturbanceSettings realistic =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/realistic.yaml");
  for (const DisturbanceSettings* d : {&none, &realistic}) {
    EXPECT_FALSE(d->accelBiasEnabled || d->vibrationEnabled);
    EXPECT_EQ(d->actuationDelay, 0.0);
    EXPECT_EQ(d->rotorTimeConstantScale, 1.0);
  }
  const DisturbanceSettings onboard =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/onboard.yaml");
  EXPECT_TRUE(onboard.accelBiasEnabled && onboard.vibrationEnabled && onboard.dragEnabled);
  EXPECT_EQ(onboard.actuationDelay, 0.01);
  EXPECT_EQ(onboard.rotorTimeConstantScale, 1.3);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"accelerometer_bias: {random_walk_mps2_per_sqrt_s: -0.01}\n", "random_walk_mps2_per_sqrt_s"},
      {"accelerometer_bias: {initial_mps2: [0.1, 0.2]}\n", "initial_mps2"},
      {"accelerometer_bias: {drift: 0.1}\n", "drift"},
      {"vibration: {accelerometer_std_mps2: -1}\n", "accelerometer_std_mps2"},
      {"vibration: {gyro_std_radps: -0.1}\n", "gyro_std_radps"},
      {"vibration: {bandwidth_hz: 0}\n", "bandwidth_hz"},
      {"vibration: {frequency_hz: 100, bandwidth_hz: 250}\n", "bandwidth_hz"},
      {"vibration: {frequncy_hz: 100}\n", "frequncy_hz"},
      {"actuation: {delay_s: -0.01}\n", "delay_s"},
      {"actuation: {delay_periods: 1}\n", "delay_periods"},
      {"rotors: {time_constant_scale: 0}\n", "time_constant_scale"},
  };
  for (const auto& [yaml, key] : bad) {
    const std::string e = loadError(yaml);
    EXPECT_NE(e.find(key), std::string::npos) << yaml << " -> '" << e << "'";
  }
  // Frequencies the 1 kHz simulation cannot represent are refused when the simulator is built.
  const RobotModelPtr robot = RobotModel::loadDefault();
  for (const std::string& yaml :
       {std::string("vibration: {frequency_hz: 600, accelerometer_std_mps2: 1}\n"),
        std::string("vibration: {accelerometer_std_mps2: 1, accelerometer_lowpass_hz: 500}\n")}) {
    const DisturbanceSettings d = loadDisturbances(writeFile("onboard_nyquist.yaml", yaml));
    try {
      QuadrotorSimulator sim(robot, d);
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("vibration."), std::string::npos) << e.what();
    }
  }
}
