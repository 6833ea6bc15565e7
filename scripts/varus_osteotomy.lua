-- Varus osteotomy of the proximal femur: an intertrochanteric cut below the femoral
-- neck and the greater trochanter, the distal fragment (the shaft, the knee and the
-- leg) turned in the frontal plane so that the neck-shaft angle falls by V degrees.
-- The head, neck and greater trochanter stay, with the gluteus
-- medius and minimus insertions; the hip abductors' moment is reported.
--
-- Geometry, femur frame (X anterior, Y superior, Z lateral; origin the centre of the
-- femoral head). The shaft axis is the one of scripts/femoral_derotation.lua (the
-- centres of bones/r_femur.asc's cross sections at y = -0.10 and -0.30). The cut is
-- normal to it through the axis's point at y = -0.07: below the abductor insertions
-- (y = -0.005 to -0.012) and the neck, above the lesser trochanter's iliopsoas
-- insertion (y = -0.054 to -0.062 lie just above the plane's height at their x and z:
-- the script reports which muscles changed length). The fragment turns about the
-- anterior axis X through that point: +V swings the shaft's distal end medially
-- ((0, -1, 0) -> (0, -cos V, -sin V)), which closes the neck-shaft angle by V: varus.
--
-- Reports, knee extended, hip flexion and rotation 0: the active moment of GMED1-3,
-- GMIN1-3 and TFL about hip_adduction, sign turned so that abduction is positive, over
-- hip abduction -14..46 deg (step 2), pre and post, for varus angles 10, 20 and 30 deg,
-- and the muscles' length changes at the neutral pose.
-- Run: reconsim run scripts/varus_osteotomy.lua --out DIR
-- Writes into DIR (--out, default "out"):
--   varus_pre.csv, varus_10.csv, varus_20.csv, varus_30.csv
--       x = hip abduction (deg), y = the abductors' moment (N m), curves = each muscle's
--   varus_osteotomy.json  the landmarks, the moments at 0 and 20 deg of abduction pre
--       and post, and post at V deg of abduction (the shaft realigned: back in its
--       presurgery direction) against pre at 0, the length changes (m), the 20 deg
--       procedure
--   varus_pre.png/.pdf, varus_20.png/.pdf  the abductors' moments about hip_adduction
--       (abduction negative), post with pre dashed (render layer only; docs/plots.md)
local rs = require("reconsim")

local m = rs.load_default()
-- The shaft axis's two points: the femur's markers shaft_proximal and shaft_distal (the
-- model's README gives their estimate), read before any cut.
local SHAFT_TOP = m:marker("shaft_proximal").position
local SHAFT_BOTTOM = m:marker("shaft_distal").position
local CUT_HEIGHT = -0.07
local VARUS = {10, 20, 30}  -- degrees
local ABDUCTORS = {"GMED1", "GMED2", "GMED3", "GMIN1", "GMIN2", "GMIN3", "TFL"}
local ABDUCTION = {from = -14, to = 46, step = 2}

local axis, cut_point = {}, {}
do
  local n = 0
  for i = 1, 3 do
    axis[i] = SHAFT_TOP[i] - SHAFT_BOTTOM[i]
    n = n + axis[i] ^ 2
  end
  for i = 1, 3 do axis[i] = axis[i] / math.sqrt(n) end
  local t = (CUT_HEIGHT - SHAFT_TOP[2]) / axis[2]
  for i = 1, 3 do cut_point[i] = SHAFT_TOP[i] + t * axis[i] end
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

-- The abductors over hip abduction, ascending, abduction positive; returns the
-- moments by angle ("abduction_20").
local function curves(tag)
  neutral()
  local s = m:sweep{coordinate = "hip_adduction", from = -ABDUCTION.to, to = -ABDUCTION.from,
                    step = ABDUCTION.step, quantity = "active_moment", muscles = ABDUCTORS}
  local n = #s.x
  local r = {x = {}, y = {}, curves = {}}
  for _, mu in ipairs(ABDUCTORS) do r.curves[mu] = {} end
  local at = {}
  for i = 1, n do
    local j = n + 1 - i
    r.x[i], r.y[i] = -s.x[j], -s.y[j]
    for _, mu in ipairs(ABDUCTORS) do r.curves[mu][i] = -s.curves[mu][j] end
    at[string.format("abduction_%d", r.x[i])] = r.y[i]
  end
  rs.write_csv("varus_" .. tag .. ".csv", r)
  return at
end

local pre_plot
local function plot(tag)
  if not rs.plot then return end  -- a build without the render layer
  neutral()
  local p = rs.plot{model = m, coordinate = "hip_adduction", from = -ABDUCTION.to,
                    to = -ABDUCTION.from, points = 31, quantity = "active_moment",
                    muscles = ABDUCTORS, width = 900, height = 600,
                    title = "hip abductors' active moment about hip_adduction, " .. tag ..
                        " (abduction is negative)",
                    compare = pre_plot, compare_label = pre_plot and "pre" or nil,
                    files = {"varus_" .. tag .. ".png", "varus_" .. tag .. ".pdf"}}
  pre_plot = pre_plot or p
end

local pre = curves("pre")
local summary = {
  landmarks = {shaft_top = SHAFT_TOP, shaft_bottom = SHAFT_BOTTOM, shaft_axis = axis,
               cut_point = cut_point},
  pre = {moments_at_abduction_0 = pre.abduction_0, moments_at_abduction_20 = pre.abduction_20},
  varus = {},
}
plot("pre")
local before = lengths()
for _, v in ipairs(VARUS) do
  local tag = string.format("%d", v)
  m:osteotomy{segment = "femur", point = cut_point, normal = axis, moving = "distal",
              rotate = {axis = {1, 0, 0}, angle = v, pivot = cut_point},
              name = "femur_distal", joint = "varus"}
  local moments = curves(tag)
  -- With the hip abducted by V the shaft is back in its presurgery direction (the
  -- limb realigned under the body): the trochanter has come up towards the ilium.
  local realigned = moments[string.format("abduction_%d", v)]
  local result = {varus_deg = v, moments_at_abduction_0 = moments.abduction_0,
                  moments_at_abduction_20 = moments.abduction_20,
                  shaft_realigned = {hip_abduction_deg = v, moment = realigned,
                                     change_percent = 100 * (realigned - pre.abduction_0) /
                                         pre.abduction_0},
                  length_change_m = {}}
  local after = lengths()
  for _, mu in ipairs(m:muscles()) do
    local change = after[mu] - before[mu]
    if math.abs(change) > 1e-9 then result.length_change_m[mu] = change end
  end
  if v == 20 then
    plot(tag)
    summary.procedure_20 = m:procedure()
  end
  summary.varus["varus_" .. tag] = result
  m:undo()
end
rs.write_json("varus_osteotomy.json", summary)
