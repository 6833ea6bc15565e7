-- The model's markers as a script reads them: m:markers, m:marker and
-- m:marker_position on the shipped model's landmarks; positions move with their segment
-- and keep their distances; a saved model keeps them; an unknown name is an error.
-- Run by ctest through `reconsim run`.
local rs = require("reconsim")
local out = arg[1]

local function near(a, b, tolerance, what)
  assert(math.abs(a - b) <= tolerance, string.format("%s: %.17g vs %.17g", what, a, b))
end

local function near3(a, b, tolerance, what)
  assert(type(a) == "table" and #a == 3, what .. ": not {x, y, z}")
  for i = 1, 3 do near(a[i], b[i], tolerance, what .. "[" .. i .. "]") end
end

local function distance(a, b)
  return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2)
end

local function expect_error(pattern, f, ...)
  local ok, message = pcall(f, ...)
  assert(not ok, "expected an error matching " .. pattern)
  assert(tostring(message):find(pattern, 1, true), tostring(message))
end

local m = rs.load_default()

-- The names, segment by segment in file order: the pelvis's first.
local names = m:markers()
local index = {}
for i, name in ipairs(names) do index[name] = i end
for _, name in ipairs({"r_asis", "hip_centre", "acetabular_roof", "r_sacroiliac",
                       "femoral_head_centre", "lesser_trochanter", "shaft_proximal",
                       "shaft_distal", "knee_centre"}) do
  assert(index[name], "marker " .. name .. " missing: " .. table.concat(names, " "))
end
assert(names[1] == "r_asis", names[1])
assert(index.r_sacroiliac < index.femoral_head_centre, "pelvis markers come first")

-- A marker as the file gives it: its segment and its position in that segment's frame,
-- the exact numbers the procedures used as constants.
local si = m:marker("r_sacroiliac")
assert(si.segment == "pelvis", si.segment)
near3(si.position, {-0.1280, 0.0385, 0.0500}, 0, "r_sacroiliac")
assert(si.weight == 1 and si.fixed == false and si.hidden == false)
local top = m:marker("shaft_proximal")
assert(top.segment == "femur", top.segment)
near3(top.position, {-0.0046, -0.1000, 0.0300}, 0, "shaft_proximal")
assert(m:marker("knee_centre").segment == "femur")

-- Positions at the pose, in the root segment's frame (the pelvis's): a pelvis marker
-- stays where it is in every pose.
m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0}
near3(m:marker_position("r_sacroiliac"), si.position, 0, "a pelvis marker at the pose")
local hip = m:marker("hip_centre").position
near3(m:marker_position("femoral_head_centre"), hip, 1e-15, "the head at the hip centre")
local knee0 = m:marker_position("knee_centre")
local shaft0 = m:marker_position("shaft_distal")
-- At the anatomical pose the femur frame is the pelvis frame moved to the hip centre.
local knee_local = m:marker("knee_centre").position
near3(knee0, {hip[1] + knee_local[1], hip[2] + knee_local[2], hip[3] + knee_local[3]}, 1e-15,
      "knee centre, femur frame parallel to the pelvis frame")

-- Flexing the hip 90 degrees swings the knee forward: about the hip centre, in the
-- sagittal plane, at the same distance.
m:set{hip_flexion = 90, hip_adduction = 10, knee_angle = -40}
near3(m:marker_position("femoral_head_centre"), hip, 1e-15, "the head stays at the hip centre")
near3(m:marker_position("r_sacroiliac"), si.position, 0, "the pelvis does not move")
local knee = m:marker_position("knee_centre")
assert(knee[1] - hip[1] > 0.3, "the knee is in front of the hip: " .. knee[1])
near(distance(knee, hip), distance(knee0, hip), 1e-14, "the femur is rigid")
near(distance(knee, m:marker_position("shaft_distal")), distance(knee0, shaft0), 1e-14,
     "two femur markers keep their distance")
-- The knee centre is a femur marker: bending the knee leaves it.
m:set("knee_angle", -90)
near3(m:marker_position("knee_centre"), knee, 0, "the knee centre is on the femur")

-- Saved and loaded again: the same markers.
m:save(out .. "/saved", "with_markers")
local again = rs.load(out .. "/saved/with_markers.jnt")
local again_names = again:markers()
assert(#again_names == #names, #again_names .. " vs " .. #names)
for i, name in ipairs(names) do
  assert(again_names[i] == name, name)
  local a, b = m:marker(name), again:marker(name)
  assert(a.segment == b.segment, name)
  near3(b.position, a.position, 0, name .. " saved")
end

-- A Chiari cut leaves the proximal ilium, and the sacroiliac joint on it, in place.
m:set{hip_flexion = 0, hip_adduction = 0, knee_angle = 0}
m:osteotomy{segment = "pelvis", point = m:marker("acetabular_roof").position,
            normal = {0, math.cos(math.rad(30)), math.sin(math.rad(30))}, moving = "distal",
            translate = {0, 0.01, -0.017}, name = "pelvis_distal", joint = "chiari"}
near3(m:marker_position("r_sacroiliac"), si.position, 0, "after the cut")
near3(m:marker("r_sacroiliac").position, si.position, 0, "after the cut, in its frame")
m:undo()
near3(m:marker_position("femoral_head_centre"), hip, 1e-15, "after the undo")

-- Bad names.
expect_error("unknown marker 'r_elbow'", m.marker, m, "r_elbow")
expect_error("unknown marker 'r_elbow'", m.marker_position, m, "r_elbow")
expect_error("string expected", m.marker, m, {})
expect_error("string expected", m.marker_position, m)
