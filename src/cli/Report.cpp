#include "Report.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "SceneOptions.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/render/SceneRenderer.h"

namespace wmrnav::cli {

void writePoses(JsonWriter& w, const std::vector<Pose2>& poses) {
  w.beginArray();
  for (const auto& p : poses) w.numbers({p.x, p.y, p.yaw});
  w.endArray();
}

void writePolygon(JsonWriter& w, const Polygon& p) {
  w.beginArray();
  for (const auto& v : p.vertices()) w.numbers({v.x(), v.y()});
  w.endArray();
}

void writePathMetrics(JsonWriter& w, const PathMetrics& m) {
  w.beginObject()
      .field("length", m.length)
      .field("max_curvature", m.maxCurvature)
      .field("normalized_curvature", m.normalizedCurvature)
      .field("aol", m.aol)
      .field("cusps", m.cusps)
      .field("smoothness", m.smoothness)
      .field("min_clearance", m.minClearance)
      .field("mean_clearance", m.meanClearance)
      .field("median_clearance", m.medianClearance)
      .field("collides", m.collides)
      .endObject();
}

void writeTrackingMetrics(JsonWriter& w, const TrackingMetrics& m) {
  w.beginObject()
      .field("success", m.success)
      .field("goal_reached", m.goalReached)
      .field("collision", m.collided)
      .field("left_bounds", m.leftBounds)
      .field("timed_out", m.timedOut)
      .field("time_to_goal_s", m.timeToGoal)
      .field("rms_cross_track_error", m.rmsCrossTrack)
      .field("max_cross_track_error", m.maxCrossTrack)
      .field("rms_heading_error", m.rmsHeadingError)
      .field("rms_wheel_speed_error", m.rmsWheelSpeedError)
      .field("control_effort", m.controlEffort)
      .field("rms_jerk", m.rmsJerk)
      .field("path_length", m.pathLength)
      .field("final_position_error", m.finalPositionError)
      .field("final_yaw_error", m.finalYawError)
      .field("steps", m.steps)
      .endObject();
}

void writeTrace(JsonWriter& w, const std::vector<TrackingSample>& trace) {
  w.beginObject();
  w.key("columns").beginArray();
  for (const char* c : {"t", "x", "y", "yaw", "u_R", "u_L", "ideal_u_R", "ideal_u_L",
                        "cross_track_error", "heading_error"})
    w.value(c);
  w.endArray();
  w.key("rows").beginArray();
  for (const auto& s : trace)
    w.numbers({s.t, s.pose.x, s.pose.y, s.pose.yaw, s.applied.uR, s.applied.uL, s.ideal.uR,
               s.ideal.uL, s.crossTrack, s.headingError});
  w.endArray();
  w.endObject();
}

std::vector<Pose2> densify(const std::vector<Pose2>& path, double step) {
  std::vector<Pose2> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const double d = (path[i].position() - path[i - 1].position()).norm();
      const int n = static_cast<int>(std::ceil(d / step));
      for (int k = 1; k < n; ++k) out.push_back(interpolate(path[i - 1], path[i], double(k) / n));
    }
    out.push_back(path[i]);
  }
  return out;
}

void writePipelineJson(const std::string& file, const Scene& scene, const PipelineResult& r) {
  AtomicOutputFile f(file);
  std::ostream& out = f.stream();
  JsonWriter w(out, 1);
  w.beginObject();
  w.field("scene", scene.sourcePath.empty() ? scene.name : scene.sourcePath);
  w.field("status", r.status.asString());
  w.field("planner", r.plannerName);
  w.field("time_s", r.planningTimeSeconds);
  if (!r.failure.empty()) w.field("failure", r.failure);
  if (!r.plannerChoices.empty()) w.field("planner_choices", r.plannerChoices);
  w.field("length", r.solved() ? r.rawMetrics.length : std::nan(""));
  w.field("expansions", static_cast<std::uint64_t>(r.expansions));
  if (r.latticeResolution > 0.0) w.field("lattice_resolution", r.latticeResolution);
  // OMPL's ParamSet prints 6 significant digits; lattice_resolution above is exact.
  w.key("planner_params").beginObject();
  for (const auto& [k, v] : r.plannerParams) w.field(k, v);
  w.endObject();
  // The margin actually used, and every attempt (a fall-back is never silent).
  w.field("margin_asked", r.marginAsked);
  w.field("margin_used", r.safetyMargin);
  w.field("margin_relaxed", r.marginRelaxed());
  w.key("margin_attempts").beginArray();
  for (const auto& a : r.marginAttempts)
    w.beginObject()
        .field("margin", a.margin)
        .field("status", a.status.asString())
        .field("time_s", a.timeSeconds)
        .endObject();
  w.endArray();
  w.key("footprint");
  writePolygon(w, scene.robot.footprint);
  w.key("start").numbers({scene.start->x, scene.start->y, scene.start->yaw});
  w.key("goal").numbers({scene.goal->x, scene.goal->y, scene.goal->yaw});
  w.key("path");
  writePoses(w, r.rawPath);
  w.key("raw_path");
  writePoses(w, densify(r.rawPath));
  w.key("metrics").beginObject();
  if (r.solved()) {
    w.key("raw");
    writePathMetrics(w, r.rawMetrics);
  }
  if (r.smoothing) {
    w.key("smoothed");
    writePathMetrics(w, r.smoothedMetrics);
  }
  w.endObject();
  if (r.smoothing) {
    const auto& s = *r.smoothing;
    w.key("smoothed_path");
    writePoses(w, densify(s.path));
    w.key("smoothing")
        .beginObject()
        .field("valid", s.valid)
        .field("order", static_cast<int>(s.pieces.empty() ? 0 : s.pieces.front().order()))
        .field("repairs", s.repairs)
        .field("fallback_stretches", s.fallbackStretches)
        .field("false_cusps_driven_forwards", s.falseCuspsDrivenForwards)
        .field("max_curvature", s.maxCurvature)
        .field("curvature_limit", r.curvatureLimit)
        .field("curvature_limit_exceeded", s.curvatureLimitExceeded)
        // Verified with the footprint grown by safety_margin; within that world the curve kept
        // clearance_kept (keep_clearance x input_clearance, capped) from every obstacle.
        .field("safety_margin", r.smoothingMargin)
        .field("input_clearance", s.inputClearance)
        .field("clearance_kept", s.clearanceMargin)
        .field("time_s", s.timeSeconds)
        .endObject();
  }
  if (r.tracking) {
    w.key("tracking").beginObject();
    w.field("controller", r.controllerName);
    w.key("metrics");
    writeTrackingMetrics(w, r.tracking->metrics);
    w.key("trace");
    writeTrace(w, r.tracking->trace);
    w.endObject();
  }
  w.endObject();
  out << "\n";
  f.commit();
}

void renderPipeline(const std::string& file, const Scene& scene, const PipelineResult& r) {
  RenderOptions ro;
  ro.title = scene.name + " — " + r.plannerName + (r.smoothing ? " + B-spline" : "") +
             (r.tracking ? " + " + r.controllerName + " tracking" : "");
  SceneRenderer R(scene, ro);
  std::vector<LegendEntry> legend;
  if (!r.expandedCells.empty()) {
    R.drawCells(r.expandedCells, r.expandedCellSize, palette::kExpanded, 0.18);
    legend.push_back({"A* expanded cells", palette::kExpanded, LegendEntry::Style::Fill});
  }
  if (r.solved()) {
    R.drawPath(r.rawPath, palette::kPath, 1.5, true);
    legend.push_back({"planned path", palette::kPath, LegendEntry::Style::Dashed});
  }
  if (r.smoothing) {
    R.drawSweptOutline(scene.robot.footprint, r.smoothing->path, palette::kSmoothed, 6, 0.12);
    R.drawPath(r.smoothing->path, palette::kSmoothed, 2.5);
    legend.push_back({"B-spline + swept footprint", palette::kSmoothed, LegendEntry::Style::Line});
  }
  if (r.tracking && !r.tracking->trace.empty()) {
    std::vector<Pose2> traj;
    for (const auto& s : r.tracking->trace) traj.push_back(s.pose);
    traj.push_back(r.tracking->finalPose);
    R.drawPath(traj, palette::kTracked, 2.0);
    const std::size_t every = std::max<std::size_t>(1, traj.size() / 25);
    for (std::size_t i = 0; i < traj.size(); i += every)
      R.drawFootprint(scene.robot.footprint, traj[i], palette::kTracked, 0.08);
    legend.push_back(
        {"executed (" + r.controllerName + ")", palette::kTracked, LegendEntry::Style::Line});
  }
  R.drawStartGoal();
  legend.push_back({"start", palette::kStart, LegendEntry::Style::Marker});
  legend.push_back({"goal", palette::kGoal, LegendEntry::Style::Marker});
  R.drawLegend(legend);
  writePngAtomically(R, file);
}

void writePngAtomically(const SceneRenderer& r, const std::string& file) {
  const std::string tmp = file + ".tmp." + std::to_string(::getpid()) + ".png";
  try {
    r.writePng(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error("cannot write " + file);
  }
}

void printPipelineSummary(const Scene& scene, const PipelineResult& r) {
  std::printf("scene       %s\n", scene.name.c_str());
  std::printf("planner     %s: %s in %.4f s", r.plannerName.c_str(), r.status.asString().c_str(),
              r.planningTimeSeconds);
  if (r.expansions) std::printf(", %llu expansions", static_cast<unsigned long long>(r.expansions));
  std::printf("\n");
  if (r.marginAsked > 0.0 || r.marginAttempts.size() > 1) {
    std::printf("margin      %.3f m used", r.safetyMargin);
    if (r.marginRelaxed()) {
      std::printf(" (FALL-BACK from %.3f m:", r.marginAsked);
      for (std::size_t i = 0; i + 1 < r.marginAttempts.size(); ++i)
        std::printf(" %.3f m %s in %.3f s;", r.marginAttempts[i].margin,
                    r.marginAttempts[i].status.asString().c_str(), r.marginAttempts[i].timeSeconds);
      std::printf(" attempts share the time limit)");
    }
    std::printf(", %zu attempt%s\n", r.marginAttempts.size(),
                r.marginAttempts.size() == 1 ? "" : "s");
    if (r.marginRelaxed())
      std::fprintf(stderr,
                   "wmrnav: warning: planned with a %.3f m safety margin instead of %.3f m\n",
                   r.safetyMargin, r.marginAsked);
  }
  if (!r.solved()) return;
  // Labels say what was run: a planner such as Smoothed(RRTConnect) already smooths its output.
  const bool plannerSmooths =
      r.plannerName.rfind("Smoothed(", 0) == 0 || r.plannerName.rfind("Simplified(", 0) == 0;
  // Curvatures: "sampled" = three-point curvature at the path's vertices (PathMetrics, the
  // figure every planner gets in benchmarks); "analytic" = the B-spline's exact maximum.
  std::printf("%s length %.3f m, max curvature %.3f 1/m (sampled), min clearance %.3f m\n",
              plannerSmooths ? "path        (the planner's own smoothed output)" : "raw path   ",
              r.rawMetrics.length, r.rawMetrics.maxCurvature, r.rawMetrics.minClearance);
  if (r.smoothing) {
    const auto& s = *r.smoothing;
    std::printf(
        "smoothed    %s: length %.3f m, max curvature %.3f 1/m (analytic; %.3f sampled), "
        "min clearance %.3f m (median %.3f m; kept %.3f m beyond the %.3f m margin), %d repairs, "
        "%d fallbacks, %d false cusps driven forwards, %.2f ms\n",
        s.valid ? "verified collision-free" : "NOT verified (raw path kept)",
        r.smoothedMetrics.length, s.maxCurvature, r.smoothedMetrics.maxCurvature,
        r.smoothedMetrics.minClearance, r.smoothedMetrics.medianClearance, s.clearanceMargin,
        r.smoothingMargin, s.repairs, s.fallbackStretches, s.falseCuspsDrivenForwards,
        s.timeSeconds * 1e3);
    if (std::isfinite(r.curvatureLimit))
      std::printf(
          "curvature   spline max %.3f 1/m (analytic) against the robot's limit %.3f 1/m: %s\n",
          s.maxCurvature, r.curvatureLimit,
          s.curvatureLimitExceeded ? "EXCEEDED (the tracker slows down there)" : "within");
  }
  if (r.tracking) {
    const auto& m = r.tracking->metrics;
    std::printf(
        "tracking    %s: %s, time %.2f s, cross-track rms %.3f / max %.3f m, "
        "wheel-speed rms error %.3f rad/s%s\n",
        r.controllerName.c_str(), m.success ? "goal reached" : "FAILED", m.timeToGoal,
        m.rmsCrossTrack, m.maxCrossTrack, m.rmsWheelSpeedError,
        m.collided ? ", COLLISION" : (m.timedOut ? ", timed out" : ""));
  }
}

}  // namespace wmrnav::cli
