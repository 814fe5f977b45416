// JSON and PNG output shared by the plan / track subcommands.
#pragma once

#include <string>
#include <vector>

#include "wmrnav/core/JsonWriter.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/render/SceneRenderer.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav::cli {

void writePoses(JsonWriter& w, const std::vector<Pose2>& poses);
void writePolygon(JsonWriter& w, const Polygon& p);
void writePathMetrics(JsonWriter& w, const PathMetrics& m);
void writeTrackingMetrics(JsonWriter& w, const TrackingMetrics& m);
/// Time series of a tracking run: columns and one row per control period.
void writeTrace(JsonWriter& w, const std::vector<TrackingSample>& trace);
/// Dense samples (<= `step` apart) of a path, for JSON outputs promised at <= 5 cm.
std::vector<Pose2> densify(const std::vector<Pose2>& path, double step = 0.05);

/// The full pipeline report (plan, smoothing, tracking parts as present).
void writePipelineJson(const std::string& file, const Scene& scene, const PipelineResult& r);
/// Scene, expanded cells faintly, raw path, smoothed path with the swept footprint, executed
/// trajectory with footprints along it.
void renderPipeline(const std::string& file, const Scene& scene, const PipelineResult& r);
/// Renders to a temporary and renames it onto `file` (no half-written PNG under the real name).
void writePngAtomically(const SceneRenderer& r, const std::string& file);
/// One-paragraph human summary on stdout.
void printPipelineSummary(const Scene& scene, const PipelineResult& r);

}  // namespace wmrnav::cli
