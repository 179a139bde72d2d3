// SPDX-License-Identifier: Apache-2.0
#include "hrvo/vision/tag_family.h"

#include <apriltag/apriltag.h>
#include <gtest/gtest.h>

#include <bit>
#include <utility>

namespace hrvo::vision {
namespace {

TEST(VisionTagFamily, Tag36h11Layout) {
  const TagFamily family = TagFamily::tag36h11();
  EXPECT_EQ(family.codeCount(), 587);
  EXPECT_EQ(family.totalWidth(), 10);
  EXPECT_EQ(family.widthAtBorder(), 8);
}

TEST(VisionTagFamily, CellsHaveWhiteRingBlackBorderAndTheCodeBits) {
  const TagFamily family = TagFamily::tag36h11();
  for (const int id : {0, 1, 42, 586}) {
    const std::vector<std::uint8_t> cells = family.cells(id);
    ASSERT_EQ(cells.size(), 100U);
    int white_inside = 0;
    for (int row = 0; row < 10; ++row) {
      for (int col = 0; col < 10; ++col) {
        const std::uint8_t cell = cells[(static_cast<std::size_t>(row) * 10) + col];
        const bool ring = row == 0 || row == 9 || col == 0 || col == 9;
        const bool border = !ring && (row == 1 || row == 8 || col == 1 || col == 8);
        if (ring) {
          EXPECT_EQ(cell, 1) << "id " << id << " ring cell " << row << "," << col;
        }
        if (border) {
          EXPECT_EQ(cell, 0) << "id " << id << " border cell " << row << "," << col;
        }
        if (!ring && !border) white_inside += cell;
      }
    }
    EXPECT_EQ(white_inside, std::popcount(family.get()->codes[id]));
  }
}

TEST(VisionTagFamily, MovesOwnership) {
  TagFamily a = TagFamily::tag36h11();
  apriltag_family* raw = a.get();
  TagFamily b = std::move(a);
  EXPECT_EQ(b.get(), raw);
  a = TagFamily::tag36h11();
  EXPECT_NE(a.get(), nullptr);
}

}  // namespace
}  // namespace hrvo::vision
