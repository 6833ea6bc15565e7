// The shapes of the surrogate bones of the Delp 1990 lower limb, each built in its segment's
// frame (X anterior, Y superior, Z lateral) from the segment's landmarks: joint centres and
// muscle attachment points of the model, plus hand-chosen anatomical proportions (radii,
// thicknesses, offsets of the parts from those landmarks), named and commented in
// BoneRecipes.cpp. The shapes are smooth, plausible stand-ins, not anatomy to measure on.
#pragma once

#include <string>

#include "reconsim/geometry/ImplicitShape.h"
#include "reconsim/geometry/SegmentLandmarks.h"

namespace reconsim {

ImplicitShape sacrum_shape(const SegmentLandmarks& pelvis);
ImplicitShape hemipelvis_shape(const SegmentLandmarks& pelvis);  // right: r_pelvis
ImplicitShape femur_shape(const SegmentLandmarks& femur);
ImplicitShape tibia_shape(const SegmentLandmarks& tibia);
ImplicitShape fibula_shape(const SegmentLandmarks& tibia);
ImplicitShape patella_shape(const SegmentLandmarks& patella);
ImplicitShape talus_shape(const SegmentLandmarks& talus);
ImplicitShape foot_shape(const SegmentLandmarks& calcn);  // calcaneus, tarsals, metatarsals
ImplicitShape toes_shape(const SegmentLandmarks& toes);   // phalanges: r_bofoot

// Which bone of a two-bone segment a muscle point belongs to, by position: on the pelvis, points
// near the midline and well behind the hip centre are on the sacrum ("sacrum"), the rest on the
// hemipelvis ("r_pelvis"); on the tibia, points lateral of the tibial shaft below the knee are
// on the fibula ("r_fibula"), the rest on the tibia ("r_tibia"). Other segments have one bone.
std::string bone_of_attachment(const SegmentLandmarks& segment, const Eigen::Vector3d& point);

}  // namespace reconsim
