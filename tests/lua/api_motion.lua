-- rs.motion as a script uses it (docs/motions.md): a small motion written here, played
-- through the shipped model; OpenSim's walk too when the sandbox lets the script read it
-- (../shared/data is outside the sandbox's folders: the walk part then prints a skip).
-- Run by ctest through `reconsim run script --out DIR -- DIR [WALK]`.
local rs = require("reconsim")
local out = arg[1]

local function read(path)
  local f = assert(io.open(path, "rb"))
  local bytes = f:read("a")
  f:close()
  return bytes
end

local function write(path, text)
  local f = assert(io.open(path, "wb"))
  f:write(text)
  f:close()
end

local function fails(message, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, "expected an error mentioning: " .. message)
  assert(tostring(err):find(message, 1, true), "got: " .. tostring(err))
end

local function near(a, b, what)
  assert(math.abs(a - b) <= 1e-12 * math.max(1, math.abs(b)), what .. ": " .. a .. " vs " .. b)
end

-- The seven right-leg columns of OpenSim's gait models, one column that drives nothing, and
-- the knee hyperextended by 5 degrees in the last frame (the 1990 knee stops at 0).
local columns = {"hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r",
                 "ankle_angle_r", "subtalar_angle_r", "mtp_angle_r", "pelvis_tx"}
local frames = {
  {0.00, 10, 0, 0, -10, 0, 0, 0, 0.1},
  {0.01, 20, 2, -3, -40, 5, 1, 10, 0.2},
  {0.02, 30, 4, -6, -70, 10, 2, 20, 0.3},
  {0.03, 15, 2, -3, -20, 0, 1, 5, 0.4},
  {0.04, 0, 0, 0, 5, -5, 0, 0, 0.5},
}
local lines = {"small walk", "version=1", "nRows=5", "nColumns=9", "inDegrees=yes", "endheader",
               "time\t" .. table.concat(columns, "\t")}
for _, row in ipairs(frames) do lines[#lines + 1] = table.concat(row, "\t") end
local small = out .. "/small.mot"
write(small, table.concat(lines, "\n") .. "\n")

-- Through the built-in mapping (the model has none of the motion's names).
local m = rs.load_default()
local r = rs.motion{model = m, file = small, quantity = "muscle_tendon_length", muscles = {"VASLAT", "SOL"},
                    csv = out .. "/small.csv", sto = out .. "/small.sto"}
assert(#r.time == 5 and r.time[3] == 0.02, "time")
assert(r.quantity == "muscle_tendon_length" and r.unit == "m", r.quantity .. " " .. r.unit)
assert(#r.muscles == 2 and r.muscles[1] == "VASLAT" and r.muscles[2] == "SOL")
assert(#r.curves.VASLAT == 5 and #r.curves.SOL == 5)
assert(r.clamped.knee_angle == 1, "the knee is clamped in one frame")
assert(r.clamped.hip_flexion == 0 and r.clamped.pelvis_tx == nil)
near(r.coordinates.knee_angle[3], -70, "knee in frame 3")
assert(r.coordinates.knee_angle[5] == 0, "hyperextension clamped to 0")
near(r.coordinates.mtp_angle[3], -20, "mtp: opposite toe axes")

-- Each frame's lengths are the model's at that pose, set by hand.
local check = rs.load_default()
for f, row in ipairs(frames) do
  check:set{hip_flexion = row[2], hip_adduction = row[3], hip_rotation = row[4],
            knee_angle = math.min(0, row[5]), ankle_angle = row[6], subtalar_angle = row[7],
            mtp_angle = -row[8]}
  near(r.curves.VASLAT[f], check:muscle("VASLAT"):length(), "VASLAT frame " .. f)
  near(r.curves.SOL[f], check:muscle("SOL"):length(), "SOL frame " .. f)
end
assert(r.curves.VASLAT[3] > r.curves.VASLAT[1] + 0.01, "the vasti lengthen with knee flexion")

-- Moment arms along the motion, about a named coordinate; `check` is at the last frame.
local arms = rs.motion{model = m, file = small, quantity = "moment_arm",
                       moment_coordinate = "knee_angle", muscles = {"VASLAT", "BIFEMSH"}}
near(arms.curves.VASLAT[5], check:muscle("VASLAT"):moment_arm("knee_angle"), "VASLAT arm")
near(arms.curves.BIFEMSH[5], check:muscle("BIFEMSH"):moment_arm("knee_angle"), "BIFEMSH arm")
assert(arms.curves.VASLAT[3] * arms.curves.BIFEMSH[3] < 0, "an extensor and a flexor")
fails("moment_arm along a motion needs the coordinate", rs.motion,
      {model = m, file = small, quantity = "moment_arm"})

-- The files: CSV with time and one column a muscle, and an OpenSim storage.
local csv = read(out .. "/small.csv")
assert(csv:find("^time %(s%),VASLAT,SOL\n"), csv)
local rows = 0
for _ in csv:gmatch("\n") do rows = rows + 1 end
assert(rows == 6, "header and 5 rows, got " .. rows)
local sto = read(out .. "/small.sto")
assert(sto:find("nRows=5", 1, true) and sto:find("endheader", 1, true), sto)
assert(sto:find("time\tVASLAT\tSOL", 1, true), sto)

-- A mapping as a table: the column's name, sign and offset are the script's.
write(out .. "/own.mot", "own\nnRows=3\nnColumns=2\ninDegrees=yes\nendheader\n" ..
                         "time\tknee_flex\n0\t0\n0.5\t45\n1\t90\n")
local own = rs.motion{model = m, file = out .. "/own.mot", muscles = "VASLAT",
                      mapping = {knee_flex = {"knee_angle", scale = -1}}}
near(own.coordinates.knee_angle[2], -45, "knee from a table mapping")
local m3 = rs.load_default()
m3:set{knee_angle = -90}
near(own.curves.VASLAT[3], m3:muscle("VASLAT"):length(), "VASLAT at 90 degrees")
local offset = rs.motion{model = m3, file = out .. "/own.mot", muscles = "VASLAT",
                         mapping = {knee_flex = {coordinate = "knee_angle", scale = -1,
                                                 offset = 10}}}
near(offset.coordinates.knee_angle[2], -35, "offset in degrees")
assert(offset.clamped.knee_angle == 1, "+10 at frame 1 is past the stop")

-- The same from a mapping file; a bad entry is reported at its line.
write(out .. "/own.map", "# knee flexion positive in the file\nknee_flex -> knee_angle scale -1\n")
local from_file = rs.motion{model = m, file = out .. "/own.mot", muscles = "VASLAT",
                            mapping = out .. "/own.map"}
assert(from_file.curves.VASLAT[3] == own.curves.VASLAT[3], "file and table mappings agree")
write(out .. "/bad.map", "# a typo\nknee_flex -> knee_angel\n")
fails("bad.map:2", rs.motion, {model = m, file = out .. "/own.mot", mapping = out .. "/bad.map"})
fails("knee_angel", rs.motion, {model = m, file = out .. "/own.mot", mapping = out .. "/bad.map"})
fails("mapping.knee_flex", rs.motion,
      {model = m, file = out .. "/own.mot", mapping = {knee_flex = "knee_angel"}})
fails("scale", rs.motion,
      {model = m, file = out .. "/own.mot", mapping = {knee_flex = {"knee_angle", scale = 0}}})

-- Bad input: a malformed motion at its line, unknown names, the sandbox's rules.
write(out .. "/short.mot", "s\nendheader\ntime\ta\tb\n0\t1\t2\n1\t3\n")
fails("short.mot:5", rs.motion, {model = m, file = out .. "/short.mot"})
fails("NOPE", rs.motion, {model = m, file = small, muscles = {"NOPE"}})
fails("unknown quantity 'lenght'", rs.motion, {model = m, file = small, quantity = "lenght"})
fails("unknown key 'muscle'", rs.motion, {model = m, file = small, muscle = "SOL"})
fails("needs file", rs.motion, {model = m})
fails("not allowed", rs.motion, {model = m, file = small, csv = "/tmp/reconsim_motion.csv"})
fails("not allowed", rs.motion, {model = m, file = "/etc/passwd"})

-- Every muscle by default; the normalized lengths are 1 at the anatomical position.
write(out .. "/still.mot", "still\nnRows=2\nnColumns=2\nendheader\ntime\tknee_angle\n" ..
                           "0\t0\n1\t0\n")
local still = rs.motion{model = rs.load_default(), file = out .. "/still.mot",
                        quantity = "muscle_tendon_length_normalized"}
assert(#still.muscles == #m:muscles(), "every muscle")
for _, name in ipairs(still.muscles) do
  near(still.curves[name][1], 1, name .. " normalized at the anatomical position")
end

-- A plot of the curves over time (with the render layer; CSV needs no display).
if rs.plot then
  rs.motion{model = m, file = small, muscles = {"SOL"}, plot = out .. "/small_plot.csv"}
  assert(read(out .. "/small_plot.csv"):find("^time %(s%),SOL"), "plot CSV")
end

-- OpenSim's walk, when the script may read it.
local walk = arg[2] or (out .. "/../../../../../shared/data/opensim-models/subject01_walk1_ik.mot")
local ok, result = pcall(rs.motion, {model = rs.load_default(), file = walk, quiet = true,
                                     csv = out .. "/walk.csv"})
if ok then
  assert(#result.time == 211, "211 frames")
  assert(#result.muscles == 44, "44 muscles")
  assert(result.clamped.knee_angle > 0, "the walk hyperextends the knee")
  print("api_motion: the walk played through the shipped model")
else
  local message = tostring(result)
  assert(message:find("not allowed", 1, true) or message:find("cannot", 1, true) or
         message:find("No such", 1, true), message)
  print("api_motion: skipping the walk (" .. message .. ")")
end
