#pragma once
/// @file Placement.h
/// @brief Where a lattice sits in patient space (DICOM LPS, millimetres).

#include <Eigen/Core>

namespace btv {

/// @brief Maps lattice coordinates (sample (i,j,k) at (i,j,k)) to patient space:
/// patient = origin + direction * diag(spacing) * lattice.
///
/// The columns of `direction` are the unit patient-space directions of the lattice x, y and z axes.
struct Placement {
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// The file gave no orientation (a NRRD without "space", a NIfTI with qform and sform codes 0,
  /// a raw file, a DICOM series without ImageOrientationPatient): the lattice axes were taken as
  /// the patient's L, P and S, and every orientation letter is a guess.
  bool assumed = false;

  [[nodiscard]] Eigen::Vector3d toPatient(const Eigen::Vector3d &lattice) const {
    return origin + direction * spacing.cwiseProduct(lattice);
  }
  bool operator==(const Placement &o) const = default;
};

} // namespace btv
