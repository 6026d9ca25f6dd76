// The LOVP chain (report 4.2, figures 4-8 to 4-10) on synthetic disparity images.

#include <gtest/gtest.h>

#include "controller/vision/lovp_chain.hpp"

namespace herbert::vision {
namespace {

DisparityImage blankImage() {
  DisparityImage image;
  for (auto& row : image.disparity) row.fill(kNoReturn);
  return image;
}

/// Fills rows [row0, row1] and columns [x0, x1] with readings of this disparity.
void fill(DisparityImage& image, int row0, int row1, int x0, int x1, std::uint8_t d) {
  for (int r = row0; r <= row1; ++r)
    for (int x = x0; x <= x1; ++x) image.disparity[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)] = d;
}

// Figure 4-10: a wall too wide to be a top, a highlight streak, a can on a bench front, and a
// blob whose sides end at different heights. Exactly one can: the can, its bottom at the
// centre of its last line, its disparity the mean of its side ends.
TEST(Lovp, Figure410StructureParsesToOneCan) {
  DisparityImage image = blankImage();
  fill(image, 0, 4, 0, 255, 40);       // the wall behind: its top is 256 px long
  fill(image, 0, 31, 200, 202, 90);    // a specular streak, 3 px wide (figure 4-6)
  fill(image, 10, 17, 100, 115, 120);  // the can: 16 px wide, 8 lines tall
  image.disparity[17][100] = 130;      // side ends at 130 and 134: mean 132
  image.disparity[17][115] = 134;
  fill(image, 18, 22, 50, 180, 110);   // the bench front it stands on
  fill(image, 7, 12, 140, 155, 100);   // a blob whose left side runs on below its right one
  fill(image, 13, 16, 140, 148, 100);
  std::array<LovpLine, kDeflections> lines;
  const CanReport report = findCan(image, &lines);
  ASSERT_EQ(report.candidates.size(), 1u);
  ASSERT_TRUE(report.seen);
  EXPECT_EQ(report.x, 107);  // (100 + 115) / 2
  EXPECT_EQ(report.y, 17);
  EXPECT_EQ(report.disparity, 132);
  EXPECT_NEAR(report.candidates[0].aspect, 8.0 * 8 / 16, 1e-12);  // 8 lines x 8 over 16 px
  // The streak is gone after stage 1, and the can's top is marked (figure 4-9, 4-10).
  EXPECT_EQ(lines[20].binary[201], 0);
  EXPECT_TRUE(lines[10].marks[107] & kMarkTop);
  EXPECT_TRUE(lines[14].marks[100] & kMarkSide);
  EXPECT_TRUE(lines[14].marks[115] & kMarkSide);
}

// 4.2: "even at a distance of six feet [a can subtends] at least 8 pixels": an 8 px can on two
// lines is still found, a 5 px one is noise.
TEST(Lovp, NarrowFeaturesAreDeletedButSmallCansKept) {
  DisparityImage image = blankImage();
  fill(image, 20, 21, 60, 67, 50);
  fill(image, 20, 25, 160, 164, 50);
  const CanReport report = findCan(image);
  ASSERT_TRUE(report.seen);
  EXPECT_EQ(report.x, 63);
  EXPECT_EQ(report.candidates.size(), 1u);
}

// 4.2: tops of 40 px or more are not cans (a can 15" away spans under 40).
// 4.2, "features narrower than 6 pixels": the sheet that grazes a can's foot lights only its
// middle (the limbs stand behind, where the sheet is already below the bench top), a run
// narrower than 6 px under the can. It is the can's, not a feature of its own: kept, the can's
// bottom on it and its aspect taken over the can's 8 px width, not the foot's 4. A narrow run
// under a wide one but not within a side's dent (4 px) of both its ends is still noise.
TEST(Lovp, CanFootNarrowerThanAFeatureIsKept) {
  DisparityImage image = blankImage();
  fill(image, 10, 11, 60, 67, 50);     // the can: 8 px, two lines
  fill(image, 12, 12, 62, 65, 48);     // its foot: 4 px, 2 in from each side
  fill(image, 10, 11, 100, 115, 70);   // a wide blob ...
  fill(image, 12, 13, 110, 112, 70);   // ... with a 3 px streak hanging 10 px in from its left
  std::array<LovpLine, kDeflections> lines;
  const CanReport report = findCan(image, &lines);
  ASSERT_TRUE(report.seen);
  EXPECT_EQ(report.y, 12);
  EXPECT_EQ(report.x, 63);  // (62 + 65) / 2
  EXPECT_EQ(report.disparity, 48);
  EXPECT_NEAR(report.candidates[static_cast<std::size_t>(report.chosen)].aspect, 3.0 * 8 / 8, 1e-12);
  EXPECT_EQ(lines[12].binary[63], 1);
  EXPECT_EQ(lines[12].binary[111], 0);
  EXPECT_EQ(lines[13].binary[111], 0);
}

TEST(Lovp, LongTopsAreNotCans) {
  DisparityImage image = blankImage();
  fill(image, 5, 20, 10, 49, 80);  // 40 px
  fill(image, 5, 20, 100, 138, 80);  // 39 px
  const CanReport report = findCan(image);
  ASSERT_EQ(report.candidates.size(), 1u);
  EXPECT_EQ(report.x, 119);
}

// 4.2: of several candidates the one whose aspect ratio is closest to 2.7 is chosen; one far
// outside the window kMinCanAspect..kMaxCanAspect is no candidate.
TEST(Lovp, ChoosesTheAspectClosestTo27) {
  DisparityImage image = blankImage();
  fill(image, 2, 5, 20, 39, 70);     // 4 lines x 8 / 20 px = 1.6
  fill(image, 2, 12, 100, 129, 70);  // 11 x 8 / 30 = 2.93
  fill(image, 2, 29, 200, 219, 70);  // 28 x 8 / 20 = 11.2: too tall
  fill(image, 20, 21, 140, 179, 70); // 2 x 8 / 40 = 0.4 (and its top is 40 px): a slab
  const CanReport report = findCan(image);
  ASSERT_EQ(report.candidates.size(), 2u);
  EXPECT_EQ(report.x, 114);
  EXPECT_EQ(report.y, 12);
}

// The chain reports once per sweep, on the last line, and starts afresh with each row 0.
TEST(Lovp, ReportsOncePerSweepLineByLine) {
  DisparityImage image = blankImage();
  fill(image, 3, 9, 30, 45, 60);
  LovpChain chain;
  for (int sweep = 0; sweep < 2; ++sweep)
    for (int row = 0; row < kDeflections; ++row) {
      DisparityLine line;
      line.row = row;
      line.disparity = image.disparity[static_cast<std::size_t>(row)];
      const auto report = chain.push(line);
      EXPECT_EQ(report.has_value(), row == kDeflections - 1);
      if (report) {
        EXPECT_TRUE(report->seen);
      }
    }
}

}  // namespace
}  // namespace herbert::vision
