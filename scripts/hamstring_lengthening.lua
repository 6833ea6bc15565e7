-- Hamstring lengthening: the tendon of semimembranosus (SEMIMEM) versus that of
-- semitendinosus (SEMITEN), each lengthened separately by 1 cm and by 2 cm.
-- Source: Delp 1990, Chapter 5 (tendon lengthenings, section 5.3; the hamstrings'
-- parameters in Table 5.1: semimembranosus has short fibers and a long tendon,
-- semitendinosus long fibers and a short tendon).
-- Knee flexion moment curves (group knee_bend) over knee -90..0 deg, step 1, hip
-- and ankle at 0; hip extension moment curves (group hip_ext) over hip flexion
-- -10..90 deg, step 1, knee extended; and both moments at the Chapter 5 body
-- position (Figure 5.1: 10 deg dorsiflexion, 20 deg knee flexion, 10 deg hip
-- flexion, other angles 0), pre and post.
-- Run: reconsim run scripts/hamstring_lengthening.lua --out DIR
-- Writes into DIR (--out, default "out"), for CASE in pre, SEMIMEM_plus1cm,
-- SEMIMEM_plus2cm, SEMITEN_plus1cm, SEMITEN_plus2cm:
--   hamstring_CASE_knee_bend.csv  (x = knee angle deg, y = knee flexion moment N m)
--   hamstring_CASE_hip_ext.csv    (x = hip flexion deg, y = hip extension moment N m)
--   hamstring_lengthening.json    (per case: the moments at the Chapter 5 pose, the
--                                  lengthened muscle's force there, curve peaks)
--   hamstring_CASE_knee_bend.png/.pdf, hamstring_CASE_hip_ext.png/.pdf  (plots of
--       the curves, the lengthened cases with the pre curve dashed; drawn only by
--       the reconsim program built with the render layer; docs/plots.md)
local rs = require("reconsim")

local m = rs.load_default()
local function pose(hip, knee, ankle)
  m:set{hip_flexion = hip, hip_adduction = 0, hip_rotation = 0, knee_angle = knee,
        ankle_angle = ankle, subtalar_angle = 0, mtp_angle = 0}
end
local function most_negative(t)  -- flexion and extension moments are negative
  local v, at = math.huge, nil
  for i = 1, #t.x do
    if t.y[i] < v then v, at = t.y[i], t.x[i] end
  end
  return v, at
end

local cases = {{name = "pre"}}
for _, mu in ipairs({"SEMIMEM", "SEMITEN"}) do
  for _, cm in ipairs({1, 2}) do
    cases[#cases + 1] = {name = string.format("%s_plus%dcm", mu, cm), muscle = mu, metres = cm / 100}
  end
end

-- A case's knee flexion and hip extension moment plots beside the pre-operative.
local pre_plots = {}
local function plot(name)
  if not rs.plot then return end  -- a build without the render layer
  local plots = {
    knee_bend = {coord = "knee_angle", from = -90, to = 0, points = 91, groups = "knee_bend"},
    hip_ext = {coord = "hip_flexion", from = -10, to = 90, points = 101, groups = "hip_ext"},
  }
  for _, curve in ipairs({"knee_bend", "hip_ext"}) do
    pose(0, 0, 0)
    local spec = plots[curve]
    spec.model, spec.width, spec.height = m, 900, 600
    spec.title = curve .. " moment, " .. name
    spec.compare, spec.compare_label = pre_plots[curve], pre_plots[curve] and "pre" or nil
    spec.files = {"hamstring_" .. name .. "_" .. curve .. ".png",
                  "hamstring_" .. name .. "_" .. curve .. ".pdf"}
    local p = rs.plot(spec)
    pre_plots[curve] = pre_plots[curve] or p
  end
end

local summary = {}
for _, c in ipairs(cases) do
  if c.muscle then m:lengthen_tendon(c.muscle, c.metres) end
  pose(0, 0, 0)
  local knee = m:sweep{coord = "knee_angle", from = -90, to = 0, step = 1, group = "knee_bend"}
  pose(0, 0, 0)
  local hip = m:sweep{coord = "hip_flexion", from = -10, to = 90, step = 1, group = "hip_ext"}
  rs.write_csv("hamstring_" .. c.name .. "_knee_bend.csv", knee)
  rs.write_csv("hamstring_" .. c.name .. "_hip_ext.csv", hip)
  plot(c.name)
  local kp, ka = most_negative(knee)
  local hp, ha = most_negative(hip)
  pose(10, -20, 10)
  local entry = {
    knee_bend_moment = m:moment("knee_angle", "knee_bend"),
    hip_ext_moment = m:moment("hip_flexion", "hip_ext"),
    knee_bend_peak = kp, knee_bend_peak_angle = ka,
    hip_ext_peak = hp, hip_ext_peak_angle = ha,
    SEMIMEM_force = m:muscle("SEMIMEM"):force(),
    SEMITEN_force = m:muscle("SEMITEN"):force(),
  }
  if c.muscle then
    entry.muscle = c.muscle
    entry.tendon_lengthening_m = c.metres
    m:undo()
  end
  summary[c.name] = entry
end
rs.write_json("hamstring_lengthening.json", summary)
