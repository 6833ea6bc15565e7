-- OpenSim models from a script: the shipped model saved as .osim with
-- m:save_osim and loaded back with rs.load gives the same muscle lengths and moment
-- arms at several poses; the copy's coordinates and muscles have the same names.
-- Run by ctest through `reconsim run`.
local rs = require("reconsim")
local out = arg[1]

local m = rs.load_default()
m:save_osim(out .. "/lower_limb.osim")
local back = rs.load(out .. "/lower_limb.osim")

local names = m:muscles()
assert(#back:muscles() == #names, "muscle count " .. #back:muscles() .. " vs " .. #names)

local poses = {
  {hip_flexion = 0, knee_angle = 0, ankle_angle = 0},
  {hip_flexion = 40, knee_angle = -60, ankle_angle = 15},
  {hip_flexion = -10, hip_adduction = 10, hip_rotation = -15, knee_angle = -85,
   ankle_angle = -30, subtalar_angle = 12, mtp_angle = 20},
}
for p, pose in ipairs(poses) do
  for name, value in pairs(pose) do
    m:set(name, value)
    back:set(name, value)
  end
  for _, muscle in ipairs(names) do
    local a, b = m:muscle(muscle), back:muscle(muscle)
    assert(math.abs(a:length() - b:length()) < 1e-9,
           string.format("pose %d %s: length %.17g vs %.17g", p, muscle, a:length(), b:length()))
    for _, c in ipairs({"hip_flexion", "knee_angle", "ankle_angle"}) do
      assert(math.abs(a:moment_arm(c) - b:moment_arm(c)) < 1e-9,
             string.format("pose %d %s about %s", p, muscle, c))
    end
  end
end

-- A path outside the output folder is refused, as for m:save.
local ok, message = pcall(m.save_osim, m, "/tmp/elsewhere.osim")
assert(not ok and tostring(message):find("is not allowed", 1, true), tostring(message))
print("api_osim: " .. #names .. " muscles equal at " .. #poses .. " poses")
