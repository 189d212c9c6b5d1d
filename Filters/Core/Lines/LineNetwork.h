// LineNetwork: stage 4 as one entry (thesis 4.2.2-4.2.4, Documentation/lines.md and fields.md).
// It chooses the lines' directions: the field's own principal directions (Tensor), or a smooth
// conjugate pair guided by them (Smooth, ConjugateLineField.h: family 1 the globally smoothest
// line field pulled towards the field's first directions, family 2 its conjugate w.r.t. S,
// 2.11). It takes the umbilics the lines start from: the ones given (stage 3's), else detected
// with UmbilicDetection's options on the field; with Smooth, the pair's own singularities. And
// it traces the network (CurvatureLineTracing.h) on the surface or in the conformal plane of a
// disc, where each line point carries its (u, v).
#pragma once

#include "Curvature/CurvatureField.h"
#include "Fields/ConjugateLineField.h"
#include "Lines/CurvatureLineTracing.h"
#include "Umbilics/UmbilicDetection.h"

#include <string>
#include <vector>

namespace pqmesh
{

/// The lines' directions.
enum class DirectionField
{
  Tensor, ///< the field's principal directions
  Smooth  ///< a smooth conjugate pair guided by them (ConjugateLineField.h)
};

struct LineNetworkOptions
{
  DirectionField Directions = DirectionField::Tensor;
  /// Smooth: the pair (its CurvatureUnit is the fields' own, set here).
  ConjugateLineFieldOptions Pair;
  /// Tensor without umbilics given: the detection's options.
  UmbilicOptions Umbilics;
  LineTracingOptions Tracing;
};

struct LineNetworkResult
{
  LineTracingResult Network;
  /// The umbilics the lines started from: the ones given, detected, or (Smooth) the pair's
  /// singularities.
  std::vector<Umbilic> Umbilics;
  /// Smooth: the pair, and the smooth field's energy and singularities.
  ConjugateLineFieldResult Pair;
  /// The lines follow stage 2's relative field (else stage 1's classical one).
  bool IsRelative = false;
  DirectionField Directions = DirectionField::Tensor;
  /// What a caller should pass on: given umbilics that were not used, the domain fallen back
  /// from (LineTracingResult::DomainFallback).
  std::vector<std::string> Warnings;
};

/// Stage 4: the network of lines of `fields` (StageFields::Field(); S's classical field sets the
/// spacing, 4.23) on `mesh`. `umbilics`: stage 3's umbilics of that field (null: detected here;
/// with Smooth not used, and a warning when manual ones are among them). `seeds`: the user's.
/// `parameters`: a conformal map of `mesh` the input carries (TraceCurvatureLines). Throws as
/// ComputeConjugateLineField, DetectUmbilics and TraceCurvatureLines: InputError for fields or
/// a map that do not fit the mesh and options out of range, NumericalError from the smooth
/// solve, CancelledError when `progress` asks to stop.
LineNetworkResult ComputeLineNetwork(const TriangleMesh& mesh, const StageFields& fields,
  const std::vector<Umbilic>* umbilics, const std::vector<UserSeed>& seeds = {},
  const LineNetworkOptions& options = {}, const ProgressCallback& progress = {},
  const Eigen::Matrix2Xd* parameters = nullptr);

} // namespace pqmesh
