-- Femoral derotation osteotomy: the femur cut across the shaft below the lesser
-- trochanter and the distal fragment (the shaft, the knee and the leg) turned about the
-- shaft axis, a correction of excessive femoral anteversion. Turning
-- the distal fragment externally by D degrees against the head and neck lowers the
-- anteversion by D.
--
-- Geometry, femur frame (X anterior, Y superior, Z lateral; origin the centre of the
-- femoral head). The shaft axis passes through the centres of the femur's cross
-- sections at y = -0.10 and y = -0.30 (the middle of the bounding box of the vertices of
-- bones/r_femur.asc within 6 mm of each level): the model's markers shaft_proximal and
-- shaft_distal, SHAFT_TOP and SHAFT_BOTTOM below. The
-- cut is the plane through SHAFT_TOP normal to the axis (below the iliopsoas and
-- pectineus insertions, y = -0.054 to -0.082, so the adductors' and vasti's
-- attachments, and the knee, go with the fragment). The rotation is about the axis,
-- pointing up, through SHAFT_TOP: positive turns the front medially (internal, as
-- hip_rotation on this right leg), so an external derotation of D degrees is angle -D.
--
-- Reports, knee extended and the other coordinates at 0: the hip rotation moments (the
-- groups hip_inrot and hip_extrot, each member counting in its group's direction)
-- over hip rotation -20..20 deg, pre and post, for derotations of 10, 20 and 30 deg,
-- and each muscle's change of muscle-tendon length at the neutral pose.
-- Run: reconsim run scripts/femoral_derotation.lua --out DIR
-- Writes into DIR (--out, default "out"):
--   derotation_pre_hip_inrot.csv, derotation_pre_hip_extrot.csv,
--   derotation_ext{10,20,30}_hip_inrot.csv, derotation_ext{10,20,30}_hip_extrot.csv
--       x = hip_rotation (deg), y = the group's moment (N m), curves = its members
--   femoral_derotation.json  the landmarks, for each derotation the moments at hip
--       rotation 0 and the muscles whose length changed (m), the 20 deg procedure
--   derotation_pre.png/.pdf, derotation_ext20.png/.pdf  the two groups' moments, post
--       with pre dashed (render layer only; docs/plots.md)
local rs = require("reconsim")

local m = rs.load_default()
-- The shaft axis's two points: the femur's markers shaft_proximal and shaft_distal (the
-- model's README gives their estimate), read before any cut.
local SHAFT_TOP = m:marker("shaft_proximal").position
local SHAFT_BOTTOM = m:marker("shaft_distal").position
local DEROTATIONS = {10, 20, 30}  -- external, degrees
local ROTATION = {from = -20, to = 20, step = 1}

local axis = {}
do
  local n = 0
  for i = 1, 3 do
    axis[i] = SHAFT_TOP[i] - SHAFT_BOTTOM[i]
    n = n + axis[i] ^ 2
  end
  for i = 1, 3 do axis[i] = axis[i] / math.sqrt(n) end
end

local function neutral()
  m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0,
        ankle_angle = 0, subtalar_angle = 0, mtp_angle = 0}
end

local function lengths()
  neutral()
  local l = {}
  for _, mu in ipairs(m:muscles()) do l[mu] = m:muscle(mu):length() end
  return l
end

local function curves(tag)
  neutral()
  local at = {}
  for _, group in ipairs({"hip_inrot", "hip_extrot"}) do
    local s = m:sweep{coordinate = "hip_rotation", from = ROTATION.from, to = ROTATION.to,
                      step = ROTATION.step, group = group}
    rs.write_csv("derotation_" .. tag .. "_" .. group .. ".csv", s)
    for i = 1, #s.x do
      if s.x[i] == 0 then at[group] = s.y[i] end
    end
  end
  return at
end

local pre_plot
local function plot(tag)
  if not rs.plot then return end  -- a build without the render layer
  neutral()
  local p = rs.plot{model = m, coordinate = "hip_rotation", from = ROTATION.from, to = ROTATION.to,
                    points = 41, groups = {"hip_inrot", "hip_extrot"}, width = 900,
                    height = 600, title = "hip rotation moments, " .. tag,
                    compare = pre_plot, compare_label = pre_plot and "pre" or nil,
                    files = {"derotation_" .. tag .. ".png",
                             "derotation_" .. tag .. ".pdf"}}
  pre_plot = pre_plot or p
end

local summary = {
  landmarks = {shaft_top = SHAFT_TOP, shaft_bottom = SHAFT_BOTTOM, shaft_axis = axis},
  pre = curves("pre"),
  derotations = {},
}
plot("pre")
local before = lengths()
for _, d in ipairs(DEROTATIONS) do
  local tag = string.format("ext%d", d)
  m:osteotomy{segment = "femur", point = SHAFT_TOP, normal = axis, moving = "distal",
              rotate = {axis = axis, angle = -d, pivot = SHAFT_TOP},
              name = "femur_distal", joint = "derotation"}
  local result = {external_rotation_deg = d, anteversion_change_deg = -d,
                  moments_at_rotation_0 = curves(tag), length_change_m = {}}
  local after = lengths()
  for _, mu in ipairs(m:muscles()) do
    local change = after[mu] - before[mu]
    if math.abs(change) > 1e-9 then result.length_change_m[mu] = change end
  end
  if d == 20 then
    plot(tag)
    summary.procedure_20 = m:procedure()
  end
  summary.derotations[tag] = result
  m:undo()
end
rs.write_json("femoral_derotation.json", summary)
