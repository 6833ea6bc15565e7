#include "reconsim/geometry/BoneRecipes.h"

#include <cmath>
#include <vector>

namespace reconsim {

namespace {

using V = Eigen::Vector3d;

Capsule sphere(const V& centre, double radius) {
  return Capsule{centre, centre, radius, radius};
}
Capsule capsule(const V& a, const V& b, double radius_a, double radius_b) {
  return Capsule{a, b, radius_a, radius_b};
}
Ellipsoid ellipsoid(const V& centre, const V& radii,
                    const Eigen::Matrix3d& axes = Eigen::Matrix3d::Identity()) {
  return Ellipsoid{centre, radii, axes};
}
V unit(const V& v) {
  return v / std::sqrt(v.squaredNorm());
}
V lerp(const V& a, const V& b, double t) {
  return a + t * (b - a);
}

// Blend widths of the smooth unions: wide where bones flare (shaft into condyles), narrow
// where parts should stay distinct (a process on a body).
constexpr double kWideBlend = 0.012;
constexpr double kBlend = 0.006;
constexpr double kNarrowBlend = 0.003;

// Femoral condyles, shared by the femur (which has them) and the tibia (whose plateau sits
// under them): their centres lie this far below the tibial frame's origin (the midpoint of the
// epicondyles), with this superoinferior semi-axis, so the condyles reach 3.4 cm below the
// epicondyles (Delp's condylar ellipse has semi-axes 3.54 cm and 2.42 cm).
constexpr double kCondyleCentreDrop = 0.012;
constexpr double kCondyleRadiusY = 0.022;

// Muscles whose pelvic points lie near the midline and well behind the hip centre are taken to
// arise from the sacrum: the half-width of the sacrum and the depth behind the acetabulum.
constexpr double kSacrumHalfWidth = 0.04;
constexpr double kSacrumBehindHip = 0.04;
// On the tibia segment, points more lateral than the tibial shaft (half-width ~1.5 cm plus the
// interosseous gap) and below the knee are on the fibula.
constexpr double kFibulaLateral = 0.02;
constexpr double kFibulaBelowKnee = -0.06;

}  // namespace

std::string bone_of_attachment(const SegmentLandmarks& segment, const Eigen::Vector3d& p) {
  if (segment.segment == "pelvis") {
    const V hip = segment.joint_with("femur").position;
    const bool sacral = std::abs(p.z()) < kSacrumHalfWidth && p.x() < hip.x() - kSacrumBehindHip;
    return sacral ? "sacrum" : "r_pelvis";
  }
  if (segment.segment == "tibia") {
    return p.z() > kFibulaLateral && p.y() < kFibulaBelowKnee ? "r_fibula" : "r_tibia";
  }
  if (segment.segment == "femur") return "r_femur";
  if (segment.segment == "patella") return "r_pat";
  if (segment.segment == "talus") return "r_talus";
  if (segment.segment == "calcn") return "r_foot";
  if (segment.segment == "toes") return "r_bofoot";
  return "";
}

// The sacrum and coccyx: a wedge-shaped plate from the sacral base (wide, at the level of the
// iliac crests' back) down and back to the coccyx. The coccyx tip lies under gluteus maximus'
// lowest origin (GMAX3), the plate's mid-level at piriformis' origin (PERI), which arises from the
// front of the sacrum.
ImplicitShape sacrum_shape(const SegmentLandmarks& pelvis) {
  const V peri = pelvis.point("PERI");
  const V gmax3 = pelvis.point("GMAX3");
  const V apex(gmax3.x() - 0.005, gmax3.y() - 0.008, 0.0);
  const V base(peri.x() + 0.03, peri.y() + 0.065, 0.0);
  const V down = apex - base;
  // Axes: along the sacrum (down and back), across it, through it.
  const Eigen::Matrix3d axes = frame_from(down, V::UnitZ());

  ImplicitShape s;
  // Tapering from the base with its alae (9 cm wide, 3.2 cm thick; hand-chosen) to the apex,
  // each level set a little further back to give the sacrum its curve.
  s.add(ellipsoid(lerp(base, apex, 0.2), V(0.032, 0.046, 0.016), axes), 0.0);
  s.add(ellipsoid(lerp(base, apex, 0.45) + V(-0.004, 0.0, 0.0), V(0.03, 0.036, 0.013), axes),
        kWideBlend);
  s.add(ellipsoid(lerp(base, apex, 0.7) + V(-0.006, 0.0, 0.0), V(0.025, 0.022, 0.011), axes),
        kWideBlend);
  // Coccyx.
  s.add(capsule(lerp(base, apex, 0.75), apex, 0.01, 0.005), kBlend);
  return s;
}

// The right hemipelvis (ilium, ischium, pubis) around the acetabulum.
ImplicitShape hemipelvis_shape(const SegmentLandmarks& pelvis) {
  const V hip = pelvis.joint_with("femur").position;
  const V asis = pelvis.point("SAR");  // sartorius arises from the anterior superior spine
  const V aiis = pelvis.point("RF");   // rectus femoris from the anterior inferior spine
  const V gmed1 = pelvis.point("GMED1");
  const V gmax1 = pelvis.point("GMAX1");
  // Gluteus medius and iliacus arise just below the crest; its summit is ~4 cm above them.
  const V crest_top = 0.5 * (pelvis.point("GMED2") + pelvis.point("ILIACUS")) + V(0.0, 0.04, 0.005);
  const V psis = 0.5 * (gmax1 + pelvis.point("GMAX2")) + V(-0.005, -0.01, 0.0);
  const V tuberosity = pelvis.mean_of({"SEMIMEM", "SEMITEN", "BIFEMLH"}) + V(0.006, 0.004, -0.006);
  const V ramus = pelvis.mean_of({"AMAG1", "AMAG2", "AMAG3"}) + V(0.004, 0.004, 0.0);
  const V symphysis_low = pelvis.point("GRA") + V(0.004, 0.004, 0.003);
  const V pubic_body = pelvis.mean_of({"ADDLONG", "GRA", "ADDBREV"}) + V(-0.002, 0.004, -0.002);
  const V pecten = pelvis.point("PECT") + V(-0.004, 0.003, 0.0);
  const V spine = pelvis.point("GEM") + V(0.004, 0.0, -0.004);  // ischial spine (gemelli)
  const V roof = hip + V(0.0, 0.03, -0.005);                    // above the acetabulum
  const V acetabulum_front = hip + V(0.018, -0.005, -0.012);
  const V acetabulum_back = hip + V(-0.024, -0.006, -0.01);
  // The acetabulum opens laterally, forwards and downwards.
  const V opening = unit(V(0.3, -0.35, 0.89));

  ImplicitShape s;
  // Iliac wing: a 1.8 cm thick plate spanning the spines, the crest and the acetabular roof.
  const V centre = 0.25 * (asis + psis + crest_top + roof);
  const Eigen::Matrix3d wing = frame_from(psis - asis, crest_top - roof);
  const double half_span = 0.5 * std::sqrt((psis - asis).squaredNorm());
  const V height = crest_top - roof;
  const double half_height =
      0.5 * std::sqrt((height - wing.col(0) * wing.col(0).dot(height)).squaredNorm());
  s.add(ellipsoid(centre, V(half_span, half_height + 0.004, 0.009), wing), 0.0);
  // The crest's rim, thicker than the wing: ASIS -> gluteus medius -> summit -> gluteus maximus
  // -> PSIS.
  s.add(capsule(asis + V(-0.004, 0.0, -0.004), gmed1 + V(0.0, 0.0, -0.005), 0.0065, 0.006), kBlend);
  s.add(capsule(gmed1 + V(0.0, 0.0, -0.005), crest_top, 0.006, 0.0065), kBlend);
  s.add(capsule(crest_top, gmax1 + V(0.0, 0.0, -0.004), 0.0065, 0.0075), kBlend);
  s.add(capsule(gmax1 + V(0.0, 0.0, -0.004), psis, 0.0075, 0.009), kBlend);
  // Posterior column to the sacroiliac joint, and the anterior border down to the AIIS.
  s.add(capsule(acetabulum_back + V(0.0, 0.012, 0.0), psis, 0.013, 0.009), kWideBlend);
  s.add(capsule(roof, aiis + V(-0.004, 0.0, -0.004), 0.012, 0.0065), kBlend);
  s.add(capsule(aiis + V(-0.004, 0.0, -0.004), acetabulum_front, 0.0065, 0.009), kBlend);
  // Acetabular body.
  s.add(sphere(hip - 0.012 * opening, 0.033), kWideBlend);
  // Ischium to the tuberosity (hamstrings), the ischial spine, the inferior ramus.
  s.add(capsule(acetabulum_back + V(0.002, -0.014, 0.0), tuberosity, 0.013, 0.011), kBlend);
  s.add(ellipsoid(tuberosity, V(0.012, 0.018, 0.011)), kBlend);
  s.add(capsule(acetabulum_back, spine, 0.01, 0.006), kBlend);
  s.add(capsule(tuberosity, ramus, 0.009, 0.007), kBlend);
  s.add(capsule(ramus, symphysis_low, 0.007, 0.008), kBlend);
  // Pubic body at the symphysis, superior ramus back to the acetabulum.
  s.add(ellipsoid(pubic_body, V(0.011, 0.017, 0.01)), kBlend);
  s.add(capsule(pubic_body, pecten, 0.009, 0.008), kBlend);
  s.add(capsule(pecten, acetabulum_front, 0.008, 0.012), kBlend);
  // The socket: a 2.45 cm hemisphere (femoral head plus cartilage) opening laterally.
  s.subtract(capsule(hip, hip + 0.05 * opening, 0.0245, 0.0245), kNarrowBlend);
  return s;
}

// The femur: head, neck, trochanters, an anteriorly bowed shaft through the thigh muscles'
// origins and insertions, condyles at the knee.
ImplicitShape femur_shape(const SegmentLandmarks& femur) {
  const V head = femur.joint_with("pelvis").position;  // the frame's origin
  const V knee = femur.joint_with("tibia").position;   // midpoint of the epicondyles
  const V greater = femur.mean_of({"GMED1", "GMED2", "GMED3", "GMIN1", "GMIN2", "GMIN3"});
  const V lesser = 0.5 * (femur.last_point("ILIACUS") + femur.last_point("PSOAS"));
  // The mid-shaft: amid the vasti's origins, the adductor longus and the short head of biceps.
  const V middle = femur.mean_of({"ADDLONG", "VASMED", "VASINT", "VASLAT", "AMAG2", "BIFEMSH"}) +
                   V(0.005, 0.0, -0.004);
  const V top(0.5 * (lesser.x() + greater.x()) + 0.006, lesser.y(),
              0.5 * (lesser.z() + greater.z()));
  const V bottom = knee + V(0.024, 0.055, 0.01);  // the shaft ends anterior and lateral
  const V neck_base = 0.5 * (greater + top) + V(0.004, 0.0, -0.006);

  ImplicitShape s;
  s.add(sphere(head, 0.023), 0.0);
  s.add(capsule(head, neck_base, 0.015, 0.017), kBlend);
  s.add(ellipsoid(greater + V(-0.002, -0.012, -0.01), V(0.02, 0.024, 0.016)), kBlend);
  s.add(sphere(lesser + V(0.004, 0.0, 0.004), 0.009), kBlend);
  s.add(capsule(neck_base, top, 0.017, 0.016), kWideBlend);
  s.add(capsule(top, middle, 0.016, 0.0135), kWideBlend);
  s.add(capsule(middle, bottom, 0.0135, 0.0145), kWideBlend);
  // Distal metaphysis flaring into the condyles and the trochlea (patellar groove).
  s.add(ellipsoid(knee + V(0.004, 0.018, 0.0), V(0.02, 0.03, 0.03)), kWideBlend);
  for (double side : {-1.0, 1.0}) {
    s.add(ellipsoid(knee + V(-0.002, -kCondyleCentreDrop, side * 0.024),
                    V(0.02, kCondyleRadiusY, 0.016)),
          kBlend);
    s.add(sphere(knee + V(-0.004, 0.004, side * 0.029), 0.011), kBlend);  // epicondyles
  }
  s.add(ellipsoid(knee + V(0.02, 0.004, 0.0), V(0.02, 0.024, 0.028)), kBlend);
  return s;
}

// The tibia: plateau under the femoral condyles, tuberosity, a shaft through the leg muscles'
// origins, the plafond and medial malleolus at the ankle.
ImplicitShape tibia_shape(const SegmentLandmarks& tibia) {
  const V origin = tibia.joint_with("femur").position;  // midpoint of the femoral epicondyles
  const V ankle = tibia.joint_with("talus").position;
  // The plateau's top: just under the femoral condyles (1 mm of cartilage overlap allowed).
  const double plateau = origin.y() - kCondyleCentreDrop - kCondyleRadiusY + 0.003;

  ImplicitShape s;
  s.add(ellipsoid(V(origin.x() + 0.002, plateau - 0.011, -0.002), V(0.027, 0.011, 0.037)), 0.0);
  s.add(ellipsoid(V(origin.x() + 0.003, plateau - 0.03, -0.002), V(0.024, 0.022, 0.03)),
        kWideBlend);
  s.add(sphere(V(origin.x() + 0.028, plateau - 0.047, 0.002), 0.01), kWideBlend);  // tuberosity
  const V upper(origin.x() + 0.006, plateau - 0.06, -0.002);
  const V middle(origin.x() + 0.008, 0.5 * (plateau + ankle.y()), -0.004);
  const V lower(ankle.x() + 0.004, ankle.y() + 0.05, -0.004);
  s.add(capsule(upper, middle, 0.019, 0.0115), kWideBlend);
  s.add(capsule(middle, lower, 0.0115, 0.013), kWideBlend);
  s.add(ellipsoid(V(ankle.x() + 0.004, ankle.y() + 0.022, -0.004), V(0.02, 0.014, 0.022)),
        kWideBlend);
  // Medial malleolus, ending 4 mm above the ankle centre.
  s.add(capsule(ankle + V(0.006, 0.025, -0.018), ankle + V(0.004, 0.011, -0.021), 0.009, 0.007),
        kBlend);
  return s;
}

// The fibula: its head at the biceps femoris insertion, a thin shaft through the peroneal and
// toe muscles' origins, the lateral malleolus in front of the peroneal tendons.
ImplicitShape fibula_shape(const SegmentLandmarks& tibia) {
  const V ankle = tibia.joint_with("talus").position;
  const V head = 0.5 * (tibia.point("BIFEMLH") + tibia.point("BIFEMSH")) + V(0.002, 0.004, -0.008);
  const V middle = tibia.mean_of({"PERLONG", "PERBREV", "FLEXHAL", "EXTDIG", "PERTERT", "EXTHAL"}) +
                   V(-0.002, 0.0, 0.001);
  // The peroneal tendons pass behind the lateral malleolus; its centre is ~1.3 cm in front.
  V malleolus =
      0.5 * (tibia.point("PERBREV", 1) + tibia.point("PERLONG", 1)) + V(0.013, 0.0015, 0.003);
  malleolus.y() = ankle.y() + 0.012;  // its tip 2 mm below the ankle centre
  const V lower = malleolus + V(0.0, 0.04, -0.002);

  ImplicitShape s;
  s.add(ellipsoid(head, V(0.012, 0.014, 0.011)), 0.0);
  s.add(capsule(head, middle, 0.0085, 0.0065), kBlend);
  s.add(capsule(middle, lower, 0.0065, 0.0075), kBlend);
  s.add(capsule(lower, malleolus, 0.0075, 0.008), kWideBlend);
  s.add(ellipsoid(malleolus, V(0.01, 0.014, 0.0075)), kBlend);
  return s;
}

// The patella: a flattened egg from its distal tip (the frame's origin) up to its base, just
// above where the quadriceps tendon (rectus femoris and the vasti) attaches.
ImplicitShape patella_shape(const SegmentLandmarks& patella) {
  const V apex = patella.joint_with("tibia").position;
  double top = apex.y();
  for (const char* muscle : {"RF", "VASMED", "VASINT", "VASLAT"}) {
    top = std::max(top, patella.last_point(muscle).y());
  }
  top += 0.004;
  ImplicitShape s;
  s.add(ellipsoid(V(apex.x() + 0.002, top - 0.022, apex.z()), V(0.0115, 0.022, 0.024)), 0.0);
  s.add(ellipsoid(apex + V(0.001, 0.012, 0.0), V(0.008, 0.012, 0.012)), kWideBlend);
  return s;
}

// The talus: the trochlear body between the malleoli (around the frame's origin, the midpoint
// of their tips), its neck and head forward and medially toward the navicular, and the posterior
// and lateral processes. No muscle attaches to it, so the proportions are hand-chosen.
ImplicitShape talus_shape(const SegmentLandmarks& talus) {
  const V centre = talus.joint_with("tibia").position;
  ImplicitShape s;
  s.add(ellipsoid(centre + V(0.003, -0.002, -0.001), V(0.017, 0.013, 0.0165)), 0.0);
  s.add(ellipsoid(centre + V(0.0, -0.009, 0.0), V(0.014, 0.008, 0.012)), kBlend);
  s.add(capsule(centre + V(0.006, -0.003, -0.002), centre + V(0.019, -0.007, -0.006), 0.009, 0.008),
        kBlend);
  s.add(ellipsoid(centre + V(0.021, -0.007, -0.006), V(0.009, 0.009, 0.011)), kBlend);
  s.add(sphere(centre + V(-0.013, -0.005, 0.002), 0.006), kBlend);
  s.add(sphere(centre + V(0.0, -0.008, 0.013), 0.006), kBlend);
  return s;
}

// The calcaneus, the other tarsals and the metatarsals, in the calcaneal frame (origin at the
// heel's lowest, most lateral, most posterior point).
ImplicitShape foot_shape(const SegmentLandmarks& calcn) {
  const V heel = calcn.joint_with("talus").position;  // the frame's origin
  const V talus = calcn.joint_with("talus").other_origin;
  const JointCentre& toe_joint = calcn.joint_with("toes");
  const V mtp = toe_joint.position;
  // The metatarsal heads lie along the MTP axis (from the 5th, lateral and behind, to the 1st).
  const V mtp_axis = unit(toe_joint.first_rotation_axis);
  const V achilles = calcn.point("SOL");  // the triceps surae's insertion on the tuber
  const V tuber = achilles + V(0.0136, -0.0145, -0.0007);
  const V anterior_process = talus + V(0.018, -0.024, 0.016);
  const V navicular = calcn.last_point("TIBPOST") + V(0.003, 0.012, 0.012);
  const V cuboid =
      0.5 * (calcn.point("PERLONG", 1) + calcn.last_point("PERBREV")) + V(0.012, 0.004, -0.012);
  const V cuneiforms = calcn.point("EXTHAL") + V(0.002, -0.014, 0.009);

  ImplicitShape s;
  s.add(ellipsoid(tuber, V(0.02, 0.02, 0.016)), 0.0);
  s.add(sphere(heel + V(0.006, 0.005, -0.004), 0.008), kBlend);
  s.add(capsule(tuber, anterior_process, 0.018, 0.013), kWideBlend);
  // The body under the talus, up to the posterior talar facet, and medially the sustentaculum
  // tali (one part: separate parts here would leave a tunnel between them).
  s.add(ellipsoid(talus + V(-0.012, -0.02, -0.004), V(0.018, 0.013, 0.02)), kWideBlend);
  s.add(ellipsoid(navicular, V(0.009, 0.013, 0.018)), kBlend);
  s.add(ellipsoid(cuboid, V(0.013, 0.011, 0.012)), kBlend);
  s.add(ellipsoid(cuneiforms, V(0.011, 0.013, 0.018)), kBlend);
  // The midfoot's core between those four: without it they could ring a tunnel.
  s.add(
      ellipsoid(0.25 * (anterior_process + navicular + cuboid + cuneiforms), V(0.02, 0.012, 0.02)),
      kWideBlend);

  // Metatarsals: the 1st between its tendons (flexor and extensor hallucis) at the head and
  // the tibialis anterior and peroneus longus insertions at the base; the 5th from the peroneus
  // brevis insertion; the 2nd's head at the MTP joint centre, the 3rd and 4th between.
  const V head1 = 0.5 * (calcn.last_point("FLEXHAL") + calcn.last_point("EXTHAL"));
  const V base1 =
      0.5 * (calcn.last_point("TIBANT") + calcn.last_point("PERLONG")) + V(0.0, 0.004, 0.004);
  const V base5 = calcn.last_point("PERBREV") + V(0.006, -0.002, -0.008);
  s.add(capsule(base1, head1, 0.0095, 0.0085), kBlend);
  s.add(sphere(head1, 0.0105), kBlend);
  const double head_offsets[4] = {0.0, -0.015, -0.03, -0.044};  // along the MTP axis
  for (int k = 0; k < 4; ++k) {
    const V head = mtp + V(-0.004, 0.0, 0.0) + head_offsets[k] * mtp_axis;
    const V base = lerp(base1, base5, 0.25 * (k + 1)) + V(0.0, k < 3 ? 0.006 : 0.0, 0.0);
    s.add(capsule(base, head, 0.0065, 0.0055), kBlend);
    s.add(sphere(head, 0.0075), kBlend);
  }
  s.add(sphere(base5, 0.009), kBlend);  // tuberosity of the 5th
  return s;
}

// The phalanges, in the toes' frame (origin at the MTP joint centre of the 2nd toe).
ImplicitShape toes_shape(const SegmentLandmarks& toes) {
  const JointCentre& mtp = toes.joint_with("calcn");
  const V origin = mtp.position;
  const V axis = unit(mtp.first_rotation_axis);
  // The hallux runs between its flexor and extensor tendons.
  const V hallux_base = 0.5 * (toes.point("FLEXHAL") + toes.point("EXTHAL")) + V(-0.012, 0.0, 0.0);
  const V hallux_tip =
      0.5 * (toes.last_point("FLEXHAL") + toes.last_point("EXTHAL")) + V(0.008, 0.0, 0.0);

  ImplicitShape s;
  s.add(capsule(hallux_base, hallux_tip, 0.01, 0.008), 0.0);
  // The bases of the lesser toes along the MTP axis, just in front of the joint centres.
  const double offsets[4] = {0.0, -0.015, -0.03, -0.044};
  const double lengths[4] = {0.045, 0.04, 0.035, 0.03};
  const V direction = unit(V(1.0, -0.05, 0.1));
  for (int k = 0; k < 4; ++k) {
    const V base = origin + V(0.006, 0.0, 0.0) + offsets[k] * axis;
    s.add(capsule(base, base + lengths[k] * direction, 0.007, 0.005), kNarrowBlend);
  }
  // The row of phalangeal bases, joining the toes as the MTP joint capsule does.
  s.add(capsule(origin + V(0.006, 0.0, 0.0) + offsets[3] * axis, hallux_base, 0.007, 0.009),
        kBlend);
  return s;
}

}  // namespace reconsim
