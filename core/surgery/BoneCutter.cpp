#include "reconsim/surgery/BoneCutter.h"

#include <utility>

namespace reconsim {

namespace {
SegmentBoneCutter& registered() {
  static SegmentBoneCutter cutter;
  return cutter;
}
}  // namespace

void set_segment_bone_cutter(SegmentBoneCutter cutter) {
  registered() = std::move(cutter);
}

const SegmentBoneCutter& segment_bone_cutter() {
  return registered();
}

}  // namespace reconsim
