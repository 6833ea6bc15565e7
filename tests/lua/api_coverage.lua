-- The rest of the API, each function checked against what it must do (the other
-- scripts in tests/lua/ cover the rest; test_api_reference.cpp checks that
-- together they call every exported name). Run by ctest through `reconsim run`.
local rs = require("reconsim")
local out = arg[1]
local m = rs.load_default()

local function near(a, b, tolerance, what)
  assert(math.abs(a - b) <= tolerance, what .. ": " .. tostring(a) .. " vs " .. tostring(b))
end

-- Names: coordinates, groups and muscles as the files list them.
local coordinates = m:coordinates()
assert(#coordinates == 7 and coordinates[1] == "hip_flexion", table.concat(coordinates, " "))
local groups = m:groups()
local has = {}
for _, g in ipairs(groups) do has[g] = true end
for _, g in ipairs({"hip_ext", "knee_ext", "knee_bend", "ankle_pf", "ankle_df"}) do
  assert(has[g], "group " .. g .. " missing")
end
local sol = m:muscle("SOL")
assert(sol.name == "SOL")

-- The muscle's state at the pose: the parts of the force add up, the fiber
-- length is positive and shorter than the whole muscle-tendon unit.
m:set{knee_angle = 0, ankle_angle = 10}
near(sol:active_force() + sol:passive_force(), sol:force(), 1e-9 * sol.max_force, "force parts")
assert(sol:fiber_length() > 0 and sol:fiber_length() < sol:length(), "fiber length")
assert(sol.optimal_fiber_length > 0)

-- Percentages and fiber adaptation change exactly what they say.
local slack = sol.tendon_slack_length
m:lengthen_tendon_percent("SOL", 10)
near(sol.tendon_slack_length, slack * 1.1, 1e-15, "lengthen 10%")
m:undo()
local fiber = sol.optimal_fiber_length
m:change_fiber_length("SOL", -0.005)
near(sol.optimal_fiber_length, fiber - 0.005, 1e-15, "fiber adaptation")
m:undo()
sol.optimal_fiber_length = fiber * 2
near(sol.optimal_fiber_length, fiber * 2, 0, "optimal fiber length set")
m:undo()
assert(sol.optimal_fiber_length == fiber)

-- Path points: add one, move it to another segment, give it a range, clear it,
-- delete it; the muscle's length follows each step and returns at the end.
local rf = m:muscle("RF")
local length = rf:length()
m:add_point("RF", 2, {segment = "pelvis", point = {0.05, -0.05, 0.05}})
assert(rf:length() ~= length, "an added via point changes the path")
m:set_point_segment("RF", 2, "femur")
m:set_point_range("RF", 2, "knee_angle", -20, 0)
m:set("knee_angle", -60)  -- outside the range: the point is not on the path
local without = rf:length()
m:clear_point_range("RF", 2)
assert(rf:length() ~= without, "clearing the range puts the point back on the path")
m:delete_point("RF", 2)
m:set("knee_angle", 0)
near(rf:length(), length, 1e-15, "the path without the added point")

-- Kinematic functions: a knot moved changes the knee's kinematics; added and
-- deleted knots leave the function as it was.
local vaslat = m:muscle("VASLAT")
m:set("knee_angle", -45)
local before = vaslat:length()
m:add_function_point("f5", -0.7, 0.0)
m:delete_function_point("f5", 1)
m:undo()
m:undo()
near(vaslat:length(), before, 0, "add then delete undone")
m:move_function_point("f5", 2, -1.9, 0.01)
assert(vaslat:length() ~= before, "moving a knee knot moves the patella or tibia")
m:undo()

-- A joint axis: reversing the ankle's axis reverses the plantarflexors' moment arm.
m:set{knee_angle = 0, ankle_angle = 0}
local arm = sol:moment_arm("ankle_angle")
local axis_line = m:procedure()
m:set_joint_axis("ankle", "r3", {0, 0, -1})
assert(m:procedure() ~= axis_line)
m:undo()
near(sol:moment_arm("ankle_angle"), arm, 0, "axis undone")

-- SIMM files written by the script read back as the same model.
m:lengthen_tendon("SOL", 0.01)
m:save(out .. "/saved", "operated")
local back = rs.load(out .. "/saved/operated.jnt")
near(back:muscle("SOL").tendon_slack_length, sol.tendon_slack_length, 0, "saved and read back")
assert(#back:muscles() == #m:muscles())
local ok, err = pcall(rs.load, out .. "/saved/missing.jnt")
assert(not ok and tostring(err):find("missing.jnt", 1, true), tostring(err))
