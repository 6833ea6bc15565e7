-- m:osteotomy as a script uses it: a femoral derotation changes the
-- muscles that cross the cut and no other, the pose survives the new segment and
-- joint, undo and redo, the procedure replays the cut, the saved model keeps it,
-- and a bad key or value is an error. Run by ctest through `reconsim run`.
local rs = require("reconsim")
local out = arg[1]

local function near(a, b, tolerance, what)
  assert(math.abs(a - b) <= tolerance, string.format("%s: %.17g vs %.17g", what, a, b))
end

local function expect_error(pattern, f, ...)
  local ok, message = pcall(f, ...)
  assert(not ok, "expected an error matching " .. pattern)
  assert(tostring(message):find(pattern, 1, true), tostring(message))
end

local m = rs.load_default()
m:set("knee_angle", -30)
m:set("hip_flexion", 20)
-- Crossing the cut: the vasti (origin above, distal points below) and the inferior
-- adductor magnus (pelvis to the distal femur). Not crossing: the gastrocnemius (it
-- starts below the cut) and gluteus medius (pelvis to the greater trochanter).
local names = {"VASMED", "AMAG3", "MEDGAS", "GMED1", "SOL"}
local crosses = {VASMED = true, AMAG3 = true}
local before = {}
for _, name in ipairs(names) do before[name] = m:muscle(name):length() end

-- The identity: a cut and no move changes nothing.
m:osteotomy{segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}}
for _, name in ipairs(names) do
  near(m:muscle(name):length(), before[name], 1e-12, name .. " after an identity cut")
end
m:undo()

-- A 20 degree derotation of the distal femur about the shaft, through the cut.
m:osteotomy{segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}, moving = "distal",
            translate = {0, 0, 0}, rotate = {axis = {0, 1, 0}, angle = 20, pivot = {0, -0.3, 0}},
            name = "distal_femur", joint = "derotation"}
assert(m:get("knee_angle") == -30 and m:get("hip_flexion") == 20, "the pose survives the cut")
local after = {}
for _, name in ipairs(names) do
  after[name] = m:muscle(name):length()
  if crosses[name] then
    assert(math.abs(after[name] - before[name]) > 1e-4, name .. " crosses the cut and changes")
  else
    near(after[name], before[name], 1e-12, name .. " does not cross the cut")
  end
end
local text = m:procedure()
assert(text:find('\nm:osteotomy{segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}, ' ..
                 'moving = "distal", translate = {0, 0, 0}, rotate = {axis = {0, 1, 0}, ' ..
                 'angle = 20, pivot = {0, -0.3, 0}}, name = "distal_femur", ' ..
                 'joint = "derotation"}\n', 1, true), text)

-- Poses and edits go on after the cut: the new joint is a joint like any other.
m:set("knee_angle", -60)
local flexed = m:muscle("VASMED"):length()
assert(flexed ~= after.VASMED)
m:set("knee_angle", -30)
near(m:muscle("VASMED"):length(), after.VASMED, 0, "back at the same pose")
m:set_joint_constant("derotation", "r1", 1, 10)
local ten = m:muscle("VASMED"):length()
assert(ten ~= after.VASMED, "a smaller derotation")
m:undo()
near(m:muscle("VASMED"):length(), after.VASMED, 0, "undo of the joint edit")

-- Undo and redo the cut, with evaluations between (the pose is planned again).
m:undo()
for _, name in ipairs(names) do near(m:muscle(name):length(), before[name], 0, name .. " undone") end
m:redo()
for _, name in ipairs(names) do near(m:muscle(name):length(), after[name], 0, name .. " redone") end

-- The procedure replays exactly on a fresh model.
local fresh = rs.load_default()
assert(load(text, "=procedure", "t", setmetatable({m = fresh}, {__index = _G})))()
fresh:set{knee_angle = -30, hip_flexion = 20}
for _, name in ipairs(names) do
  near(fresh:muscle(name):length(), after[name], 0, name .. " replayed")
end

-- Saved and read back, the cut is still there.
m:save(out .. "/osteotomy", "cut")
local back = rs.load(out .. "/osteotomy/cut.jnt")
back:set{knee_angle = -30, hip_flexion = 20}
for _, name in ipairs(names) do
  near(back:muscle(name):length(), after[name], 1e-12, name .. " saved and read back")
end

-- A pelvic cut above the hip (the pelvis is the root): the hip goes with the fragment.
local p = rs.load_default()
local gmed_before = p:muscle("GMED1"):length()
p:osteotomy{segment = "pelvis", point = {-0.07, -0.03, 0.08}, normal = {0, 1, 0},
            translate = {0.01, 0, 0.01}, rotate = {axis = {1, 0, 0}, angle = 15}}
assert(p:muscle("GMED1"):length() ~= gmed_before, "the hip moved under the gluteus medius")

-- Bad input.
local cut = {segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}}
local function with(changes)
  local t = {}
  for k, v in pairs(cut) do t[k] = v end
  for k, v in pairs(changes) do t[k] = v end
  return t
end
local q = rs.load_default()
expect_error("unknown key 'nromal'", q.osteotomy, q, with{nromal = {0, 1, 0}})
expect_error("unknown key 'pviot'", q.osteotomy, q,
             with{rotate = {axis = {0, 1, 0}, angle = 5, pviot = {0, 0, 0}}})
expect_error("osteotomy needs normal = {x, y, z}", q.osteotomy, q,
             {segment = "femur", point = {0, -0.3, 0}})
expect_error("normal must be a table of 3 numbers", q.osteotomy, q, with{normal = false})
expect_error("osteotomy needs segment = NAME", q.osteotomy, q, with{segment = 3})
expect_error("moving must be \"distal\" or \"proximal\"", q.osteotomy, q, with{moving = "up"})
expect_error("osteotomy rotate needs angle = DEGREES", q.osteotomy, q,
             with{rotate = {axis = {0, 1, 0}}})
expect_error("osteotomy rotate needs axis = {x, y, z}", q.osteotomy, q, with{rotate = {angle = 5}})
expect_error("rotate must be a table", q.osteotomy, q, with{rotate = 5})
expect_error("point must be a table of 3 numbers", q.osteotomy, q, with{point = {1, 2}})
expect_error("unknown segment 'humerus'", q.osteotomy, q, with{segment = "humerus"})
expect_error("the cutting plane's normal must not be zero", q.osteotomy, q,
             with{normal = {0, 0, 0}})
expect_error("joint hip lies on the cutting plane", q.osteotomy, q, with{point = {0, 0, 0}})
expect_error("already has a segment named 'tibia'", q.osteotomy, q, with{name = "tibia"})
assert(not q:procedure():find("osteotomy", 1, true), "no rejected cut was recorded")
