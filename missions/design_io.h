// The gain design's outputs (`simauv design`, design/gain_design.h): DIR/vehicle/ (the vehicle
// folder with the designed [G] rows, `source: derived`), DIR/design.json and
// DIR/step_responses.csv.
#pragma once

#include <filesystem>
#include <string>

#include "design/gain_design.h"

namespace simauv {

/// The note a designed [G] row carries: the method, the point and the targets.
std::string DesignNote(const design::GainDesign& design);

/// design.json's text: targets, the changed gains, the fits before and after, the modes and
/// margins of both linearisations, the step responses' figures, the optimiser's stop.
std::string GainDesignJson(const std::string& vehicle_name, const design::GainDesign& design);

/// step_responses.csv's text: `loop, t_s, step, linear, nonlinear` (errors from the new set
/// point in m or deg).
std::string StepResponsesCsv(const std::vector<design::StepResponse>& steps);

/// Writes dir/vehicle (a copy of `vehicle_folder` with the designed rows rewritten and read
/// back), dir/design.json and dir/step_responses.csv.
/// @throws InputError if the vehicle folder does not read; std::runtime_error if it cannot be
///         written or does not read back to the designed gains
void WriteGainDesign(const std::filesystem::path& dir, const std::filesystem::path& vehicle_folder,
    const Vehicle& vehicle, const design::GainDesign& design);

}  // namespace simauv
