-- The joint editor's restore and the muscle editor's "attach to bone", as a script
-- uses them: m:restore_joint and m:attach_point_to_bone.
local rs = require("reconsim")
local m = rs.load_default()

local function near(a, b, tolerance)
  return math.abs(a - b) <= tolerance
end

local function expect_error(pattern, f, ...)
  local ok, message = pcall(f, ...)
  assert(not ok, "expected an error matching " .. pattern)
  assert(tostring(message):find(pattern, 1, true), tostring(message))
end

-- Restoring the knee undoes the edits of its joint and of its splines.
m:set("knee_angle", -60)
local rf = m:muscle("RF")
local length, arm = rf:length(), rf:moment_arm("knee_angle")
m:move_function_point("f5", 1, -10, 0.01)   -- the first knot of the knee's tx spline
m:set_joint_axis("knee", "r3", {0.1, 0, 1})
m:set_joint_constant("knee", "tz", 1, 0.004)
local edited = rf:length()
assert(edited ~= length, "the edits move the rectus femoris path")
m:restore_joint("knee")
assert(rf:length() == length and rf:moment_arm("knee_angle") == arm)
assert(m:get("knee_angle") == -60, "restoring a joint keeps the pose")
assert(m:procedure():find('\nm:restore_joint("knee")\n', 1, true), m:procedure())
m:undo()
assert(rf:length() == edited)
m:redo()
assert(rf:length() == length)
expect_error("unknown joint 'elbow'", m.restore_joint, m, "elbow")

-- Attaching the soleus origin to the tibia and fibula: the point goes onto the bone,
-- a second attach leaves it there, and the procedure records a plain move_point.
m:set("knee_angle", 0)
local sol = m:muscle("SOL")
local sol_length = sol:length()
local p = m:attach_point_to_bone("SOL", 1)
assert(type(p) == "table" and #p == 3)
for k = 1, 3 do assert(math.type(p[k]) == "float" and p[k] == p[k]) end
local q = m:attach_point_to_bone("SOL", 1)
for k = 1, 3 do assert(near(q[k], p[k], 1e-12), "a point on the bone stays there") end
m:undo()   -- the second attach
local moved = sol:length()
assert(moved ~= sol_length, "the origin moved onto the bone surface")
local text = m:procedure()
assert(text:find('m:move_point("SOL", 1, {', 1, true), text)
assert(not text:find("attach", 1, true), "the procedure holds the numbers, not the search")

-- The procedure replays exactly, without looking for bone files.
local fresh = rs.load_default()
assert(load(text, "=procedure", "t", setmetatable({m = fresh}, {__index = _G})))()
assert(fresh:muscle("SOL"):length() == moved)
assert(fresh:procedure() == text)

-- Undo puts the point back.
m:undo()
assert(sol:length() == sol_length)

expect_error("unknown muscle 'NOPE'", m.attach_point_to_bone, m, "NOPE", 1)
expect_error("muscle SOL has no point 99", m.attach_point_to_bone, m, "SOL", 99)
expect_error("muscle SOL has no point 0", m.attach_point_to_bone, m, "SOL", 0)
