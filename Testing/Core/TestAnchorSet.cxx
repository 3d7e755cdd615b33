// SPDX-License-Identifier: AGPL-3.0-or-later
// Anchors CSV: reading (header, blank lines, spaces, CRLF), exact round trips, and every
// rejected input naming its line.
#include "AnchorSet.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

namespace crossvol
{
namespace
{
std::string temporaryPath(const std::string& name)
{
  return ::testing::TempDir() + "/crossvol_anchors_" + name;
}

std::string writeTemporary(const std::string& name, const std::string& content)
{
  const std::string path = temporaryPath(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(AnchorCsv, ReadsHeaderCaseSpacesBlankLinesAndCrlf)
{
  const std::string path = writeTemporary(
    "good.csv", " ID , X,y , Z \r\n0,1.5,-2,3e-3\r\n\r\n  7 , 0.25 ,1 , -4.5\r\n12,1e300,-0,5\n\n");
  std::vector<Anchor> anchors;
  ASSERT_EQ(readAnchorsCsv(path, anchors), "");
  ASSERT_EQ(anchors.size(), 3u);
  EXPECT_EQ(anchors[0].id, 0);
  EXPECT_EQ(anchors[0].position, (Vec3{ 1.5, -2, 3e-3 }));
  EXPECT_EQ(anchors[1].id, 7);
  EXPECT_EQ(anchors[1].position, (Vec3{ 0.25, 1, -4.5 }));
  EXPECT_EQ(anchors[2].id, 12);
  EXPECT_EQ(anchors[2].position, (Vec3{ 1e300, 0, 5 }));
}

TEST(AnchorCsv, HeaderOnlyIsAnEmptySet)
{
  std::vector<Anchor> anchors(3);
  ASSERT_EQ(readAnchorsCsv(writeTemporary("headerOnly.csv", "id,x,y,z\n"), anchors), "");
  EXPECT_TRUE(anchors.empty());
}

TEST(AnchorCsv, WriteReadRoundTripIsExact)
{
  // Random doubles over many magnitudes, plus values that need all 17 digits.
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<Anchor> anchors;
  for (Id id = 0; id < 200; ++id)
  {
    Anchor anchor;
    anchor.id = 3 * id + 1;
    for (double& x : anchor.position)
    {
      x = std::ldexp(mantissa(random), exponent(random));
    }
    anchors.push_back(anchor);
  }
  anchors.push_back({ 1000, { 0.1, 1.0 / 3.0, std::nextafter(1.0, 2.0) } });
  anchors.push_back({ 1001,
    { std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(), -0.0 } });
  const std::string path = temporaryPath("roundTrip.csv");
  ASSERT_EQ(writeAnchorsCsv(path, anchors), "");
  std::vector<Anchor> read;
  ASSERT_EQ(readAnchorsCsv(path, read), "");
  ASSERT_EQ(read.size(), anchors.size());
  for (size_t k = 0; k < anchors.size(); ++k)
  {
    EXPECT_EQ(read[k].id, anchors[k].id);
    EXPECT_EQ(read[k].position, anchors[k].position) << "anchor " << anchors[k].id;
  }
}

TEST(AnchorCsv, WriteRefusesWhatCannotBeReadBack)
{
  const std::string path = temporaryPath("unwritable.csv");
  EXPECT_TRUE(
    test::contains(writeAnchorsCsv(path, { { 1, { 0, std::nan(""), 0 } } }), "non-finite"));
  EXPECT_TRUE(test::contains(writeAnchorsCsv(path, { { -2, { 0, 0, 0 } } }), "negative id"));
  EXPECT_TRUE(test::contains(
    writeAnchorsCsv(path, { { 4, { 0, 0, 0 } }, { 4, { 1, 0, 0 } } }), "duplicate anchor id 4"));
  EXPECT_TRUE(test::contains(writeAnchorsCsv("/nonexistent/dir/a.csv", {}), "cannot write"));
}

struct BadCsv
{
  const char* name;
  const char* content;
  const char* expected; ///< substring of the message, with the line number
};

class AnchorCsvBadFiles : public ::testing::TestWithParam<BadCsv>
{
};

TEST_P(AnchorCsvBadFiles, AreRejectedWithLineNumber)
{
  const BadCsv& bad = GetParam();
  std::vector<Anchor> anchors{ { 99, { 1, 2, 3 } } };
  const std::string error = readAnchorsCsv(writeTemporary(bad.name, bad.content), anchors);
  EXPECT_TRUE(test::contains(error, bad.expected));
  ASSERT_EQ(anchors.size(), 1u) << "a failed read must leave the anchors untouched";
  EXPECT_EQ(anchors[0].id, 99);
}

INSTANTIATE_TEST_SUITE_P(Rejected,
  AnchorCsvBadFiles,
  ::testing::Values(BadCsv{ "empty", "", "empty file, expected the header 'id,x,y,z'" },
    BadCsv{ "missingHeader", "0,1,2,3\n", ":1: expected the header 'id,x,y,z', found '0,1,2,3'" },
    BadCsv{ "wrongHeader", "id,x,y\n", ":1: expected the header" },
    BadCsv{ "duplicateId",
      "id,x,y,z\n3,0,0,0\n4,1,1,1\n3,2,2,2\n",
      ":4: duplicate anchor id 3 (first on line 2)" },
    BadCsv{ "nonNumericCoordinate", "id,x,y,z\n0,1,two,3\n", ":2: y 'two' is not a finite number" },
    BadCsv{ "trailingGarbage", "id,x,y,z\n0,1,2,3abc\n", ":2: z '3abc' is not a finite number" },
    BadCsv{ "emptyField", "id,x,y,z\n0,1,,3\n", ":2: y '' is not a finite number" },
    BadCsv{ "nonNumericId", "id,x,y,z\nA,1,2,3\n", ":2: id 'A' is not a non-negative integer" },
    BadCsv{ "fractionalId", "id,x,y,z\n1.5,1,2,3\n", ":2: id '1.5'" },
    BadCsv{ "negativeId", "id,x,y,z\n-1,1,2,3\n", ":2: id '-1' is not a non-negative integer" },
    BadCsv{ "hugeId", "id,x,y,z\n99999999999,1,2,3\n", ":2: id '99999999999'" },
    BadCsv{ "tooFewFields", "id,x,y,z\n0,1,2\n", ":2: expected 4 fields 'id,x,y,z', found 3" },
    BadCsv{ "tooManyFields",
      "id,x,y,z\n\n0,1,2,3,4\n",
      ":3: expected 4 fields 'id,x,y,z', found 5" },
    BadCsv{ "nan", "id,x,y,z\n0,nan,2,3\n", ":2: x 'nan' is not a finite number" },
    BadCsv{ "infinity", "id,x,y,z\n0,1,-inf,3\n", ":2: y '-inf' is not a finite number" },
    BadCsv{ "overflow", "id,x,y,z\n0,1,2,1e999\n", ":2: z '1e999' is not a finite number" }),
  [](const auto& info) { return std::string(info.param.name); });

TEST(AnchorCsv, MissingFile)
{
  std::vector<Anchor> anchors;
  EXPECT_TRUE(test::contains(readAnchorsCsv("/nonexistent/anchors.csv", anchors), "cannot open"));
}

TEST(AnchorValidation, AcceptsGoodSetsAndNamesTheFirstBadAnchor)
{
  EXPECT_EQ(validateAnchors({}), "");
  EXPECT_EQ(validateAnchors({ { 0, { 0, 0, 0 } }, { 5, { 0, 0, 0 } } }), "");
  EXPECT_EQ(validateAnchors({ { 0, { 0, 0, 0 } }, { 5, { 0, 0, 1 } }, { 5, { 1, 0, 0 } } }),
    "duplicate anchor id 5");
  EXPECT_EQ(validateAnchors({ { 2, { 0, std::numeric_limits<double>::infinity(), 0 } } }),
    "anchor 2 has a non-finite position");
}
} // namespace
} // namespace crossvol
