-- Run by ctest through `reconsim run`: the API as a script uses it.
local rs = require("reconsim")
assert(rs.api_version == "0.6.0")

local m = rs.load_default()
assert(#m:muscles() == 44)

-- Knee extension with the hip extended peaks near 30 degrees of flexion
-- (section 4.5.2 of the dissertation).
local t = m:sweep{coordinate = "knee_angle", from = -90, to = 0, step = 1, group = "knee_ext"}
local best, at = -math.huge, nil
for i = 1, #t.x do
  if t.y[i] > best then best, at = t.y[i], t.x[i] end
end
assert(best > 200 and best < 230, "peak knee extension moment " .. best)
assert(at <= -22 and at >= -38, "angle of the peak " .. at)

-- A muscle's moment is its force times its moment arm.
m:set{knee_angle = -30, ankle_angle = 5}
local rf = m:muscle("RF")
assert(math.abs(rf:moment("knee_angle") - rf:force() * rf:moment_arm("knee_angle")) < 1e-9)

-- Errors are Lua errors that pcall catches, with a clear message.
local ok, err = pcall(m.muscle, m, "NOPE")
assert(not ok and err:find("unknown muscle 'NOPE'"), err)

rs.write_csv(arg[1] .. "/knee_ext.csv", t)
rs.write_json(arg[1] .. "/knee_ext.json", {peak = best, angle = at})
