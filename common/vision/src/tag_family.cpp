// SPDX-License-Identifier: Apache-2.0
#include "hrvo/vision/tag_family.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <utility>

#include "hrvo/base/check.h"

namespace hrvo::vision {

TagFamily TagFamily::tag36h11() { return TagFamily(tag36h11_create(), &tag36h11_destroy); }

TagFamily::TagFamily(apriltag_family* family, void (*destroy)(apriltag_family*))
    : family_(family), destroy_(destroy) {
  HRVO_CHECK(family_ != nullptr, "libapriltag returned no tag family");
}

TagFamily::~TagFamily() {
  if (family_ != nullptr) destroy_(family_);
}

TagFamily::TagFamily(TagFamily&& other) noexcept
    : family_(std::exchange(other.family_, nullptr)), destroy_(other.destroy_) {}

TagFamily& TagFamily::operator=(TagFamily&& other) noexcept {
  if (this != &other) {
    if (family_ != nullptr) destroy_(family_);
    family_ = std::exchange(other.family_, nullptr);
    destroy_ = other.destroy_;
  }
  return *this;
}

int TagFamily::codeCount() const { return static_cast<int>(family_->ncodes); }
int TagFamily::totalWidth() const { return family_->total_width; }
int TagFamily::widthAtBorder() const { return family_->width_at_border; }

std::vector<std::uint8_t> TagFamily::cells(int id) const {
  HRVO_CHECK(id >= 0 && id < codeCount(), "tag id out of range");
  const int total = family_->total_width;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(total) * total, 0);
  // The white ring just outside the black border (the border itself is black, as are cells
  // not set by a bit); with a reversed border the ring is inside and the outside stays black.
  const int ring_width = family_->width_at_border + (family_->reversed_border ? 0 : 2);
  const int ring_start = (total - ring_width) / 2;
  const int ring_end = ring_start + ring_width - 1;
  for (int row = ring_start; row <= ring_end; ++row) {
    for (int col = ring_start; col <= ring_end; ++col) {
      if (row == ring_start || row == ring_end || col == ring_start || col == ring_end) {
        cells[static_cast<std::size_t>(row) * total + col] = 1;
      }
    }
  }
  const std::uint64_t code = family_->codes[id];
  const int border_start = (total - family_->width_at_border) / 2;
  const std::uint32_t nbits = family_->nbits;
  for (std::uint32_t i = 0; i < nbits; ++i) {
    if (((code >> (nbits - i - 1U)) & 1U) != 0) {
      // Positions are stored unsigned but are negative for some families: cast to signed.
      const int x = static_cast<std::int32_t>(family_->bit_x[i]) + border_start;
      const int y = static_cast<std::int32_t>(family_->bit_y[i]) + border_start;
      HRVO_CHECK(x >= 0 && x < total && y >= 0 && y < total, "tag bit outside the tag");
      cells[static_cast<std::size_t>(y) * total + x] = 1;
    }
  }
  return cells;
}

}  // namespace hrvo::vision
