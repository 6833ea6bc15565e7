-- Sensitivity of muscle force to tendon slack length and optimal fiber length:
-- Delp 1990, section 4.6 (the force of muscles with long tendons relative to their
-- fibers is most sensitive to the tendon's length) and Chapter 5.
-- For MEDGAS, RF, SEMITEN and GRA: the nominal model and 5% changes of each
-- parameter (tendon slack length +5% and -5%, optimal fiber length +5% and -5%),
-- each applied alone to the nominal model (undo in between). For each condition,
-- the muscle's active force curve over its main coordinate (MEDGAS: ankle -40..30
-- deg with the knee extended; RF, SEMITEN, GRA: knee -90..0 deg with hip and ankle
-- at 0), step 1, and the peak active force and the angle of the peak.
-- Run: reconsim run scripts/tendon_sensitivity.lua --out DIR
-- Writes into DIR (--out, default "out"):
--   sensitivity_MUSCLE_CONDITION.csv  (x = angle deg, y = active force N), for
--       MUSCLE in MEDGAS, RF, SEMITEN, GRA and CONDITION in nominal, tendon_plus5,
--       tendon_minus5, fiber_plus5, fiber_minus5
--   tendon_sensitivity.json  (per muscle: coordinate, nominal parameters, and per
--       condition the peak active force, its angle, and the change of the peak
--       relative to nominal, percent, and the active force at the Chapter 5 body
--       position, Figure 5.1: hip flexion 10, knee -20, ankle 10 deg, others 0)
--   sensitivity_MUSCLE.png/.pdf  (the nominal active force curve and, dashed, those
--       of the four changes; drawn only by the reconsim program built with the
--       render layer; docs/plots.md)
local rs = require("reconsim")

local muscles = {
  {name = "MEDGAS", coord = "ankle_angle", from = -40, to = 30},
  {name = "RF", coord = "knee_angle", from = -90, to = 0},
  {name = "SEMITEN", coord = "knee_angle", from = -90, to = 0},
  {name = "GRA", coord = "knee_angle", from = -90, to = 0},
}
local conditions = {
  {name = "nominal"},
  {name = "tendon_plus5", apply = function(m, mu) m:lengthen_tendon_percent(mu, 5) end},
  {name = "tendon_minus5", apply = function(m, mu) m:shorten_tendon_percent(mu, 5) end},
  {name = "fiber_plus5", apply = function(m, mu) m:change_fiber_length_percent(mu, 5) end},
  {name = "fiber_minus5", apply = function(m, mu) m:change_fiber_length_percent(mu, -5) end},
}

local m = rs.load_default()
local summary = {}
for _, spec in ipairs(muscles) do
  local h = m:muscle(spec.name)
  local entry = {coordinate = spec.coord,
                 tendon_slack_length = h.tendon_slack_length,
                 optimal_fiber_length = h.optimal_fiber_length,
                 conditions = {}}
  local nominal_peak
  local changed = {}  -- the curves of the changed conditions, for the plot
  local function plot_spec()
    return {model = m, coord = spec.coord, from = spec.from, to = spec.to,
            points = spec.to - spec.from + 1, quantity = "active_force", muscles = spec.name}
  end
  for _, c in ipairs(conditions) do
    if c.apply then c.apply(m, spec.name) end
    m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0,
          ankle_angle = 0, subtalar_angle = 0, mtp_angle = 0}
    local t = m:sweep{coord = spec.coord, from = spec.from, to = spec.to, step = 1,
                      quantity = "active_force", muscles = {spec.name}}
    rs.write_csv("sensitivity_" .. spec.name .. "_" .. c.name .. ".csv", t)
    if rs.plot_data and c.apply then changed[c.name] = rs.plot_data(plot_spec()) end
    local best, at = -math.huge, nil
    for i = 1, #t.x do
      if t.y[i] > best then best, at = t.y[i], t.x[i] end
    end
    nominal_peak = nominal_peak or best
    m:set{hip_flexion = 10, knee_angle = -20, ankle_angle = 10}  -- Figure 5.1 pose
    local at_pose = h:active_force()
    entry.conditions[c.name] = {
      peak_active_force = best, peak_angle = at,
      peak_change_percent = (best - nominal_peak) / nominal_peak * 100,
      chapter5_active_force = at_pose,
      tendon_slack_length = h.tendon_slack_length,
      optimal_fiber_length = h.optimal_fiber_length,
    }
    if c.apply then m:undo() end
  end
  if rs.plot then  -- a build with the render layer; the model is nominal again
    m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0,
          ankle_angle = 0, subtalar_angle = 0, mtp_angle = 0}
    local p = plot_spec()
    p.title, p.width, p.height = spec.name .. " active force, nominal and 5% changes", 900, 600
    p.snapshots = changed
    p.files = {"sensitivity_" .. spec.name .. ".png",
               "sensitivity_" .. spec.name .. ".pdf"}
    rs.plot(p)
  end
  summary[spec.name] = entry
end
rs.write_json("tendon_sensitivity.json", summary)
