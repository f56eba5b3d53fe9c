#pragma once
/// @file Orientation.h
/// @brief Anatomical orientation letters for lattice axes in DICOM patient space (LPS).
///
/// In LPS, +x points to the patient's Left, +y to Posterior and +z to Superior. An axis whose
/// direction is (1,0,0) therefore runs from Right to Left and is written "R→L".

#include "core/Placement.h"

#include <Eigen/Core>

#include <string>

namespace btv {

/// @brief The letter of the patient direction a vector points to most: L, R, P, A, S or I.
char dominantLetter(const Eigen::Vector3d &lps);

/// @brief "R→L" style label for an axis direction: the letter it comes from, an arrow, the letter
/// it goes to. Oblique axes (dominant component below cos 10°) get " (oblique)" appended.
std::string axisLabel(const Eigen::Vector3d &lps);

/// @brief "x: R→L  y: A→P  z: I→S" for the three lattice axes of a placement.
std::string orientationSummary(const Placement &placement);

/// @brief The three-letter orientation code in the ITK/DICOM sense of "where each axis points
/// to", e.g. "LPS" for an identity direction.
std::string orientationCode(const Placement &placement);

} // namespace btv
