// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolStretcher
 * @brief Straightens the interior curves and smooths the interior patches of a decomposed model
 * (paper section 4, eq. 2 and 3), so that its C-polys distort less under the mean-value maps.
 *
 * Input port 0: a model decomposed into C-polys (output of vtkCrossVolPeeler).
 * Input port 1: the template.
 * Output: the same grid (same points in the same order, same cells and labels) with moved
 * points: curve vertices by eq. 2, patch vertices by eq. 3, free vertices within three rings by
 * the relaxed uniform Laplacian, Lambda = 0.25; surface vertices and anchors never move and a
 * move that would make a tet non-positive (exact orientation), or flatten one below ShapeFloor,
 * is refused (crossvol::stretchSkeleton, Filters/Core/Stretching.h). Field data: `StretchSweeps`,
 * `StretchMoves`, `StretchRefused`.
 */
#pragma once

#include "CrossVolFiltersModule.h"
#include "vtkCrossVolStageAlgorithm.h"

class CROSSVOLFILTERS_EXPORT vtkCrossVolStretcher : public vtkCrossVolStageAlgorithm
{
public:
  static vtkCrossVolStretcher* New();
  vtkTypeMacro(vtkCrossVolStretcher, vtkCrossVolStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Relaxation factor of eq. 2 and 3 (default 0.25, the paper's).
  vtkSetClampMacro(Lambda, double, 0.0, 1.0);
  vtkGetMacro(Lambda, double);
  ///@}
  ///@{
  /// Upper bound on the sweeps (default 1000); sweeps stop earlier once the largest move is below
  /// Tolerance (the hand with 21 anchors: after about 180).
  vtkSetClampMacro(MaximumSweeps, int, 0, 100000);
  vtkGetMacro(MaximumSweeps, int);
  ///@}
  ///@{
  /// A sweep whose largest move is below this fraction of the bounding-box diagonal ends the
  /// sweeps: the moves are trivial. Default: crossvol::StretchingOptions' (1e-4; Stretching.h
  /// has the measured choice).
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}
  ///@{
  /// The shape guard: a move may not leave a tet around the vertex with a shape (6 sqrt(2) V /
  /// rms edge length^3; 1 regular, 0 flat) below min(its shape before, ShapeFloor). Default:
  /// crossvol::StretchingOptions' (Filters/Core/Stretching.h has the measured choice); 0 turns
  /// the guard off (only inverted tets are refused), 1 refuses every move that flattens a tet.
  vtkSetClampMacro(ShapeFloor, double, 0.0, 1.0);
  vtkGetMacro(ShapeFloor, double);
  ///@}
  ///@{
  /// Figures of the last update.
  vtkGetMacro(Sweeps, int);
  vtkGetMacro(Moves, vtkIdType);
  vtkGetMacro(Refused, vtkIdType);
  ///@}

protected:
  vtkCrossVolStretcher();
  ~vtkCrossVolStretcher() override = default;
  std::string RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi) override;
  const char* StageDescription() const override;
  void AddFieldData(vtkFieldData* fieldData) const override;

  double Lambda = 0.25;
  int MaximumSweeps; ///< set from crossvol::StretchingOptions by the constructor
  double Tolerance;  ///< the same
  double ShapeFloor; ///< set from crossvol::StretchingOptions by the constructor
  int Sweeps = 0;
  vtkIdType Moves = 0;
  vtkIdType Refused = 0;

private:
  vtkCrossVolStretcher(const vtkCrossVolStretcher&) = delete;
  void operator=(const vtkCrossVolStretcher&) = delete;
};
