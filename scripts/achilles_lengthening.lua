-- Achilles tendon lengthening: the tendons of soleus (SOL) and of both heads of
-- gastrocnemius (MEDGAS, LATGAS) lengthened by 1 cm and by 2 cm.
-- Source: Delp 1990, Chapter 5 (tendon lengthenings; methods in section 5.3) and
-- the Achilles lengthening of section 4.7.
-- Plantarflexion moment curves (group ankle_pf) over ankle -40..30 deg, step 1,
-- knee extended (0 deg), other coordinates 0, before and after; and the moments and
-- forces at the Chapter 5 body position (Figure 5.1: 10 deg dorsiflexion, 20 deg
-- knee flexion, 10 deg hip flexion, all other angles 0).
-- Run: reconsim run scripts/achilles_lengthening.lua --out DIR
-- Writes into DIR (--out, default "out"):
--   achilles_pre_ankle_pf.csv, achilles_plus1cm_ankle_pf.csv,
--   achilles_plus2cm_ankle_pf.csv   (x = ankle angle deg, y = ankle_pf sum N m,
--                                    one column per group member)
--   achilles_lengthening.json       (per condition: the ankle_pf moment and each
--                                    lengthened muscle's force and ankle moment at
--                                    the Chapter 5 pose, the curve's peak)
--   achilles_pre_ankle_pf.png/.pdf, achilles_plus1cm_ankle_pf.png/.pdf,
--   achilles_plus2cm_ankle_pf.png/.pdf  (plots of the curve, the lengthened ones
--       with the pre curve dashed; drawn only by the reconsim program built with
--       the render layer; docs/plots.md)
local rs = require("reconsim")

local achilles = {"SOL", "MEDGAS", "LATGAS"}
local conditions = {
  {name = "pre", metres = 0},
  {name = "plus1cm", metres = 0.01},
  {name = "plus2cm", metres = 0.02},
}

local function pose(m, hip, knee, ankle)
  m:set{hip_flexion = hip, hip_adduction = 0, hip_rotation = 0, knee_angle = knee,
        ankle_angle = ankle, subtalar_angle = 0, mtp_angle = 0}
end

local m = rs.load_default()

-- The plantarflexion moment plot of a condition, PNG and PDF, the pre-operative
-- curve beside the others (rs.plot returns the curves it drew).
local pre_plot
local function plot(name)
  if not rs.plot then return end  -- a build without the render layer
  local p = rs.plot{model = m, coord = "ankle_angle", from = -40, to = 30, points = 71,
                    groups = "ankle_pf", width = 900, height = 600,
                    title = "ankle plantarflexion moment, Achilles " .. name,
                    compare = pre_plot, compare_label = pre_plot and "pre" or nil,
                    files = {"achilles_" .. name .. "_ankle_pf.png",
                             "achilles_" .. name .. "_ankle_pf.pdf"}}
  pre_plot = pre_plot or p
end
local summary = {chapter5_pose = {hip_flexion = 10, knee_angle = -20, ankle_angle = 10},
                 conditions = {}}
for _, c in ipairs(conditions) do
  if c.metres > 0 then
    for _, mu in ipairs(achilles) do m:lengthen_tendon(mu, c.metres) end
  end
  pose(m, 0, 0, 0)
  local curve = m:sweep{coord = "ankle_angle", from = -40, to = 30, step = 1, group = "ankle_pf"}
  rs.write_csv("achilles_" .. c.name .. "_ankle_pf.csv", curve)
  plot(c.name)
  local peak, at = math.huge, nil  -- plantarflexion moments are negative
  for i = 1, #curve.x do
    if curve.y[i] < peak then peak, at = curve.y[i], curve.x[i] end
  end
  pose(m, 10, -20, 10)
  local entry = {tendon_lengthening_m = c.metres,
                 ankle_pf_moment = m:moment("ankle_angle", "ankle_pf"),
                 curve_peak_moment = peak, curve_peak_angle = at, muscles = {}}
  for _, mu in ipairs(achilles) do
    local h = m:muscle(mu)
    entry.muscles[mu] = {force = h:force(), ankle_moment = h:moment("ankle_angle"),
                         tendon_slack_length = h.tendon_slack_length}
  end
  summary.conditions[c.name] = entry
  if c.metres > 0 then
    for _ = 1, #achilles do m:undo() end  -- back to the nominal model
  end
end
rs.write_json("achilles_lengthening.json", summary)
