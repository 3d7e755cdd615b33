// SPDX-License-Identifier: AGPL-3.0-or-later
// labelCPolys: once the patches exist, the pieces between them become the C-polys.
#include "TestMeshes.h"

#include "CPolyLabelling.h"
#include "DecompositionValidator.h"

#include <gtest/gtest.h>

using namespace crossvol;

namespace
{
std::vector<TemplateComplex> templates()
{
  return { test::singleTetTemplate(), test::twoTetTemplate(), test::cubeFiveTetTemplate(),
    test::octahedronTemplate(), test::splitTetTemplate(), test::kuhnGridTemplate(2) };
}
} // namespace

TEST(CPolyLabelling, RecoversTheCellsOfRefinedModels)
{
  for (const TemplateComplex& psi : templates())
  {
    for (unsigned seed : { 1u, 2u })
    {
      ModelComplex model = test::randomlyRefinedModel(psi, 200, seed);
      const std::vector<Id> expected = model.tetDomain;
      model.tetDomain.assign(expected.size(), InvalidId);
      ASSERT_EQ(labelCPolys(model, psi), "");
      EXPECT_EQ(model.tetDomain, expected);
      const auto violations = validateDecomposition(model, psi);
      EXPECT_TRUE(violations.empty()) << formatViolations(violations);
    }
  }
}

TEST(CPolyLabelling, AMissingInteriorPatchMergesTwoCells)
{
  const TemplateComplex psi = test::cubeFiveTetTemplate();
  ModelComplex model = test::randomlyRefinedModel(psi, 200, 3);
  // Drop every face of one interior patch: its two cells become one piece.
  Id interiorFace = InvalidId;
  for (Id f = 0; f < static_cast<Id>(psi.faces.size()) && interiorFace == InvalidId; ++f)
  {
    interiorFace = psi.isBoundaryFace(f) ? InvalidId : f;
  }
  ASSERT_NE(interiorFace, InvalidId);
  auto& faces = model.patchFaces;
  faces.erase(std::remove_if(faces.begin(), faces.end(), [&](const LabeledFace& f) { return f.domain == interiorFace; }),
    faces.end());
  const std::vector<Id> before = model.tetDomain;
  const std::string error = labelCPolys(model, psi);
  EXPECT_NE(error.find("is no template cell"), std::string::npos) << error;
  EXPECT_EQ(model.tetDomain, before); // untouched on failure
}

TEST(CPolyLabelling, NeedsTheBoundaryPatches)
{
  const TemplateComplex psi = test::singleTetTemplate();
  ModelComplex model = test::randomlyRefinedModel(psi, 50, 4);
  model.patchFaces.clear();
  EXPECT_NE(labelCPolys(model, psi).find("decompose the boundary first"), std::string::npos);
}
