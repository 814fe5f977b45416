#include "wmrnav/control/Simulator.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

// Arc length searched ahead of the last progress for the error metrics: the robot covers at most
// a few centimetres per step, and a short window never jumps to a nearby other part of the path.
constexpr double kWindow = 1.0;
// Clearance queries are capped: skipping needs only "clear by more than the next few steps", and
// the bounded query ignores obstacles beyond the cap (much cheaper in large maps).
constexpr double kClearanceCap = 1.0;

void validate(const SimOptions& o) {
  if (!(o.rate > 0.0) || !std::isfinite(o.rate))
    throw InvalidArgument("simulate: rate must be positive");
  if (!(o.timeout > 0.0) || !std::isfinite(o.timeout))
    throw InvalidArgument("simulate: timeout must be positive and finite");
  // The step count is rate * timeout; bound it before it overflows an int or sizes the trace
  // (about 100 bytes a step): kMaxSimSteps is ~1 GB of trace.
  const double steps = std::ceil(o.timeout * o.rate - 1e-9);
  if (!(steps <= static_cast<double>(kMaxSimSteps)))
    throw InvalidArgument("simulate: rate " + std::to_string(o.rate) + " Hz x timeout " +
                          std::to_string(o.timeout) + " s = " + std::to_string(steps) +
                          " steps, above the limit of " + std::to_string(kMaxSimSteps));
  if (!(1.0 / o.rate > 0.0)) throw InvalidArgument("simulate: rate too high (zero time step)");
  const auto& d = o.disturbances;
  if (!(d.slip >= 0.0 && d.slip < 1.0)) throw InvalidArgument("simulate: slip must be in [0, 1)");
  if (!(d.wheelSpeedNoise >= 0.0) || !(d.initialPositionStd >= 0.0) || !(d.initialYawStd >= 0.0) ||
      !(d.slipStd >= 0.0) || !(d.posePositionNoise >= 0.0) || !(d.poseYawNoise >= 0.0))
    throw InvalidArgument("simulate: noise levels must be non-negative");
  if (!(d.maxWheelAccel > 0.0) || !(d.motorTimeConstant >= 0.0) ||
      !std::isfinite(d.motorTimeConstant) ||
      !(d.wheelSpeedLimitFactor > 0.0 && d.wheelSpeedLimitFactor <= 1.0))
    throw InvalidArgument(
        "simulate: need max wheel accel > 0, motor time constant >= 0, limit factor in (0, 1]");
  if (o.start && !o.start->isFinite()) throw InvalidArgument("simulate: start not finite");
}

}  // namespace

void SimDisturbances::apply(const DisturbanceProfile& p) {
  if (std::string r = p.invalidReason(); !r.empty())
    throw InvalidArgument("disturbance profile " + p.name + ": " + r);
  seed = p.seed;
  wheelSpeedNoise = p.wheelSpeedNoise;
  slip = p.slipMean;
  slipStd = p.slipStd;
  maxWheelAccel = p.maxWheelAccel;
  motorTimeConstant = p.motorTimeConstant;
  wheelSpeedLimitFactor = p.wheelSpeedLimitFactor;
  posePositionNoise = p.posePositionNoise;
  poseYawNoise = p.poseYawNoise;
}

SimResult simulateTrace(const ReferencePath& path, Controller& controller, const SimOptions& o,
                        const CollisionWorld* world) {
  validate(o);
  RobotDescription plantRobot = o.robot ? *o.robot : controller.drive().robot();
  // The profile's drive limits act on the plant (the controller keeps its own model).
  plantRobot.maxWheelSpeed *= o.disturbances.wheelSpeedLimitFactor;
  plantRobot.maxWheelAccel = std::min(plantRobot.maxWheelAccel, o.disturbances.maxWheelAccel);
  const DiffDrive plant(plantRobot);
  const double dt = 1.0 / o.rate;
  const int maxSteps = static_cast<int>(std::ceil(o.timeout * o.rate - 1e-9));
  const auto& dist = o.disturbances;
  std::mt19937_64 rng(dist.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);

  Pose2 pose = o.start ? *o.start : path.front();
  pose = Pose2(pose.transform(dist.initialOffset.position()).x(),
               pose.transform(dist.initialOffset.position()).y(),
               wrapAngle(pose.yaw + dist.initialOffset.yaw));
  if (dist.initialPositionStd > 0.0 || dist.initialYawStd > 0.0) {
    pose.x += dist.initialPositionStd * gauss(rng);
    pose.y += dist.initialPositionStd * gauss(rng);
    pose.yaw = wrapAngle(pose.yaw + dist.initialYawStd * gauss(rng));
  }

  controller.setPath(path);
  const double vNominal = o.nominalSpeed > 0.0 ? o.nominalSpeed : controller.nominalSpeed();
  const double r = plant.wheelRadius(), L = plant.halfAxle();

  SimResult res;
  TrackingMetrics& m = res.metrics;
  if (o.recordTrace) res.trace.reserve(static_cast<std::size_t>(maxSteps) + 1);

  const bool checking = world && o.checkCollisions;
  const double radius = checking ? world->circumscribedRadius() : 0.0;
  double clearance = 0.0, travelled = 0.0;  // collision-check skipping (see header)
  if (checking) {
    if (world->inCollision(pose)) {
      m.collided = true;
      m.collisionTime = 0.0;
    }
    clearance = m.collided ? 0.0 : world->clearance(pose, kClearanceCap);
  }
  auto outOfBounds = [&](const Pose2& p) {
    if (!world) return false;
    const Bounds& b = world->bounds();
    return p.x < b.xmin || p.x > b.xmax || p.y < b.ymin || p.y > b.ymax;
  };
  if (outOfBounds(pose)) m.leftBounds = true;

  double sumCt2 = 0.0, sumTh2 = 0.0, sumW2 = 0.0, sumJ2 = 0.0;
  int nJerk = 0;
  double prevV = 0.0, prevA = 0.0;
  WheelSpeeds prevApplied{}, wheel{};
  // Exact discretisation of the first-order lag for a setpoint held over the step.
  const double lagAlpha =
      dist.motorTimeConstant > 0.0 ? 1.0 - std::exp(-dt / dist.motorTimeConstant) : 1.0;
  std::size_t leg = 0;
  double legProgress = 0.0;
  double stallS = 0.0, stallT = 0.0;  // abortStallTime bookkeeping
  int k = 0;
  bool stopped = m.collided && o.stopOnCollision;
  for (; k < maxSteps && !stopped; ++k) {
    const double t = k * dt;
    Pose2 seen = pose;
    if (dist.posePositionNoise > 0.0 || dist.poseYawNoise > 0.0) {
      seen.x += dist.posePositionNoise * gauss(rng);
      seen.y += dist.posePositionNoise * gauss(rng);
      seen.yaw = wrapAngle(seen.yaw + dist.poseYawNoise * gauss(rng));
    }
    const WheelSpeeds cmd = controller.computeCommand(seen, t);
    if (controller.goalReached()) {
      m.goalReached = true;
      m.timeToGoal = t;
      break;
    }
    WheelSpeeds u = plant.limitAcceleration(prevApplied, plant.saturate(cmd), dt);
    prevApplied = u;  // the drive's setpoint ramp; lag and disturbances act after it
    if (lagAlpha < 1.0) {
      wheel.uR += lagAlpha * (u.uR - wheel.uR);
      wheel.uL += lagAlpha * (u.uL - wheel.uL);
      u = wheel;
    }
    if (dist.wheelSpeedNoise > 0.0) {
      u.uR += dist.wheelSpeedNoise * gauss(rng);
      u.uL += dist.wheelSpeedNoise * gauss(rng);
    }
    if (dist.slip > 0.0 || dist.slipStd > 0.0) {
      double sR = dist.slip, sL = dist.slip;
      if (dist.slipStd > 0.0) {
        sR = std::clamp(sR + dist.slipStd * gauss(rng), 0.0, 0.95);
        sL = std::clamp(sL + dist.slipStd * gauss(rng), 0.0, 0.95);
      }
      u.uR *= 1.0 - sR;
      u.uL *= 1.0 - sL;
    }

    // Errors against the path, from the simulator's own monotone projection on the leg the
    // controller drives (a path with cusps folds back on itself: a projection on the whole path
    // would jump across the cusp).
    const std::size_t legIdx = controller.legIndex();
    if (legIdx != leg) {
      leg = legIdx;
      legProgress = 0.0;
    }
    const GearLeg& gl = controller.legs()[leg];
    ReferencePath::Projection pr = gl.path->project(pose.position(), legProgress, kWindow);
    legProgress = pr.s;
    pr.s += gl.s0;
    const double g = gl.gear;
    const double headingErr = angleDiff(pr.pose.yaw, g > 0 ? pose.yaw : pose.yaw + M_PI);
    WheelSpeeds ideal{};
    if (controller.phase() == TrackingPhase::kTracking && !controller.turningInPlace() &&
        !controller.docking())
      // Saturated like any command (curvature kept): where the path bends tighter than the
      // wheels allow at the nominal speed, the ideal is the fastest feasible exact following.
      // Reversing: v = -v_nominal, omega = v_nominal kappa (kappa along the travel).
      ideal = plant.saturate({g * vNominal * (1.0 + g * pr.curvature * L) / r,
                              g * vNominal * (1.0 - g * pr.curvature * L) / r});
    if (std::abs(pr.lateral) > o.abortCrossTrack) {
      m.aborted = true;
      stopped = true;
      break;
    }
    if (controller.phase() == TrackingPhase::kTracking) {
      if (pr.s > stallS + 0.05 || controller.turningInPlace() || controller.docking()) {
        stallS = pr.s;
        stallT = t;
      } else if (t - stallT > o.abortStallTime) {
        m.aborted = true;
        stopped = true;
        break;
      }
    }
    sumCt2 += pr.lateral * pr.lateral;
    m.maxCrossTrack = std::max(m.maxCrossTrack, std::abs(pr.lateral));
    sumTh2 += headingErr * headingErr;
    const double eR = u.uR - ideal.uR, eL = u.uL - ideal.uL;
    sumW2 += 0.5 * (eR * eR + eL * eL);
    m.controlEffort += (u.uR * u.uR + u.uL * u.uL) * dt;

    const double v = plant.toTwist(u).v;
    const double a = (v - prevV) / dt;
    if (k >= 1) {
      const double j = (a - prevA) / dt;
      sumJ2 += j * j;
      ++nJerk;
    }
    prevV = v;
    prevA = a;

    if (o.recordTrace) res.trace.push_back({t, pose, cmd, u, ideal, pr.lateral, headingErr, pr.s});

    const Pose2 next = plant.step(pose, u, dt, o.integrator);
    m.pathLength += std::hypot(next.x - pose.x, next.y - pose.y);
    if (checking && !m.collided) {
      // Arc length (>= chord) plus rotation bounds every footprint point's displacement.
      travelled += std::abs(v) * dt + radius * std::abs(angleDiff(next.yaw, pose.yaw));
      if (travelled >= clearance) {
        if (world->motionInCollision(pose, next)) {
          m.collided = true;
          m.collisionTime = t + dt;
          if (o.stopOnCollision) stopped = true;
        } else {
          clearance = world->clearance(next, kClearanceCap);
          travelled = 0.0;
        }
      }
    }
    if (outOfBounds(next)) {
      m.leftBounds = true;
      if (o.stopOnCollision) stopped = true;
    }
    pose = next;
  }
  m.steps = k;
  if (!m.goalReached && !stopped) {
    // One last look: the controller may finish exactly at the time-out.
    controller.computeCommand(pose, k * dt);
    m.goalReached = controller.goalReached();
    if (m.goalReached) m.timeToGoal = k * dt;
  }
  m.timedOut = !m.goalReached && !stopped;
  const int n = std::max(1, m.steps);
  m.rmsCrossTrack = std::sqrt(sumCt2 / n);
  m.rmsHeadingError = std::sqrt(sumTh2 / n);
  m.rmsWheelSpeedError = std::sqrt(sumW2 / n);
  m.rmsJerk = nJerk > 0 ? std::sqrt(sumJ2 / nJerk) : 0.0;
  const Pose2& goal = path.back();
  m.finalPositionError = std::hypot(goal.x - pose.x, goal.y - pose.y);
  m.finalYawError = angleDiff(goal.yaw, pose.yaw);
  const bool yawOk =
      !controller.trackerOptions().alignFinalYaw || std::abs(m.finalYawError) <= o.goalYawTolerance;
  m.success = m.goalReached && !m.collided && !m.leftBounds &&
              m.finalPositionError <= o.goalPositionTolerance && yawOk;
  res.finalPose = pose;
  return res;
}

TrackingMetrics simulate(const CollisionWorld& world, const ReferencePath& path,
                         Controller& controller, const SimOptions& options) {
  SimOptions o = options;
  o.recordTrace = false;
  return simulateTrace(path, controller, o, &world).metrics;
}

TrackingMetrics simulate(const ReferencePath& path, Controller& controller,
                         const SimOptions& options) {
  SimOptions o = options;
  o.recordTrace = false;
  return simulateTrace(path, controller, o, nullptr).metrics;
}

}  // namespace wmrnav
