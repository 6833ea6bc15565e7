-- Rectus femoris transfer to the sartorius tendon, performed to correct
-- stiff-legged gait: Delp 1990, section 4.9 ("transferring the insertion of the
-- rectus femoris to the tendon of sartorius ... on the knee flexion/extension
-- moments" and "the sensitivity ... to the exact location of rectus femoris
-- attachment").
-- Two variants, each from the nominal model (undo in between):
--   insertion_only: RF's insertion (point 3, on the patella) transferred to SAR's
--     insertion, segment tibia {0.0243, -0.084, -0.0252} (SAR's last path point).
--     RF keeps its femoral via point (active beyond 83.65 deg of knee flexion).
--   sartorius_path: as above, and the transferred tendon follows the sartorius
--     path: RF's femoral via point moved to SAR's point on the medial femoral
--     condyle {-0.003, -0.3568, -0.0421} (its knee range removed) and SAR's two
--     tibial via points {-0.0056, -0.0419, -0.0399}, {0.006, -0.0589, -0.0383} added
--     before the insertion. The dissertation gives no coordinates for the
--     transfer: both variants are estimates of the attachment.
-- Knee -90..0 deg, step 1, hip and ankle at 0: the knee_ext and knee_bend group
-- moments, RF's own knee moment and its knee moment arm, pre and post.
-- Run: reconsim run scripts/rectus_femoris_transfer.lua --out DIR
-- Writes into DIR (--out, default "out"), for CASE in pre, insertion_only,
-- sartorius_path:
--   rf_CASE_knee_ext.csv, rf_CASE_knee_bend.csv   (group moments, N m)
--   rf_CASE_rf_moment.csv                          (RF's knee moment, N m)
--   rf_CASE_rf_moment_arm.csv                      (RF's knee moment arm, m)
--   rectus_femoris_transfer.json  (per case: at knee 0, -30, -60 and -90 the group
--       moments, RF's moment and moment arm; RF's path; the procedures)
--   rf_CASE_knee_moment_arm.png/.pdf  (RF's knee moment arm versus knee angle, the
--       transfers with the pre curve dashed; drawn only by the reconsim program
--       built with the render layer; docs/plots.md)
--   rf_CASE_knee_moments.png/.pdf     (the knee_ext and knee_bend group moments and
--       RF's own, likewise)
local rs = require("reconsim")

local SAR_INSERTION = {0.0243, -0.084, -0.0252}
local SAR_FEMUR = {-0.003, -0.3568, -0.0421}
local SAR_TIBIA = {{-0.0056, -0.0419, -0.0399}, {0.006, -0.0589, -0.0383}}

local m = rs.load_default()
local function neutral()
  m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0,
        ankle_angle = 0, subtalar_angle = 0, mtp_angle = 0}
end

local function curves(tag)
  neutral()
  local range = {from = -90, to = 0, step = 1}
  local function sw(t)
    t.coord, t.from, t.to, t.step = "knee_angle", range.from, range.to, range.step
    return m:sweep(t)
  end
  local ext = sw{group = "knee_ext"}
  local bend = sw{group = "knee_bend"}
  local rf = sw{muscles = {"RF"}}
  local arm = sw{muscles = {"RF"}, quantity = "moment_arm"}
  rs.write_csv("rf_" .. tag .. "_knee_ext.csv", ext)
  rs.write_csv("rf_" .. tag .. "_knee_bend.csv", bend)
  rs.write_csv("rf_" .. tag .. "_rf_moment.csv", rf)
  rs.write_csv("rf_" .. tag .. "_rf_moment_arm.csv", arm)
  local at = {}
  for i = 1, #ext.x do
    local x = ext.x[i]
    if x == 0 or x == -30 or x == -60 or x == -90 then
      at[string.format("knee_%d", x)] = {knee_ext = ext.y[i], knee_bend = bend.y[i],
                                          rf_moment = rf.y[i], rf_moment_arm = arm.y[i]}
    end
  end
  return {at = at}
end

-- Plots of each case beside the pre-operative curves.
local pre_plots = {}
local function plot(tag)
  if not rs.plot then return end  -- a build without the render layer
  neutral()
  local plots = {
    knee_moment_arm = {quantity = "moment_arm", muscles = {"RF"},
                       title = "RF knee moment arm, " .. tag},
    knee_moments = {groups = {"knee_ext", "knee_bend"}, muscles = {"RF"},
                    title = "knee moments, " .. tag},
  }
  for _, name in ipairs({"knee_moment_arm", "knee_moments"}) do
    local spec = plots[name]
    spec.model, spec.coord, spec.from, spec.to, spec.points = m, "knee_angle", -90, 0, 91
    spec.width, spec.height = 900, 600
    spec.compare, spec.compare_label = pre_plots[name], pre_plots[name] and "pre" or nil
    spec.files = {"rf_" .. tag .. "_" .. name .. ".png",
                  "rf_" .. tag .. "_" .. name .. ".pdf"}
    local p = rs.plot(spec)
    pre_plots[name] = pre_plots[name] or p
  end
end

local summary = {pre = curves("pre")}
plot("pre")

m:transfer("RF", {segment = "tibia", point = SAR_INSERTION})
summary.insertion_only = curves("insertion_only")
plot("insertion_only")
summary.insertion_only.procedure = m:procedure()
m:undo()

m:clear_point_range("RF", 2)
m:move_point("RF", 2, SAR_FEMUR)
m:transfer("RF", {segment = "tibia", point = SAR_INSERTION})
m:add_point("RF", 3, {segment = "tibia", point = SAR_TIBIA[1]})
m:add_point("RF", 4, {segment = "tibia", point = SAR_TIBIA[2]})
summary.sartorius_path = curves("sartorius_path")
plot("sartorius_path")
summary.sartorius_path.procedure = m:procedure()
rs.write_json("rectus_femoris_transfer.json", summary)
