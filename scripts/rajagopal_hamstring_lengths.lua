-- The hamstrings of Rajagopal et al. 2016's full-body model (OpenSim's
-- Rajagopal2016.osim, read with rs.load): the muscle-tendon lengths and the knee and
-- hip moment arms of semimembranosus (semimem_r), semitendinosus (semiten_r) and the
-- long and short heads of biceps femoris (bflh_r, bfsh_r) over knee flexion
-- (knee_angle_r 0..120 deg, step 2), at 0 and at 60 deg of hip flexion
-- (hip_flexion_r), the other coordinates at the model's default pose. The knee
-- flexors shorten as the knee flexes, and the three that cross the hip lengthen with
-- hip flexion; bfsh_r, which does not cross it, has a hip moment arm of exactly 0.
--
-- The model is OpenSim's file, not shipped with ReconSim. The script reads it from
-- arg[1], or by default from the shared data folder beside the checkout
-- (../shared/data/opensim-models/Rajagopal2016.osim from the checkout), which the
-- sandbox lets it read when that folder is given with --read:
--   reconsim run scripts/rajagopal_hamstring_lengths.lua --out DIR \
--       --read ../shared/data/opensim-models
--   reconsim run scripts/rajagopal_hamstring_lengths.lua --out DIR --read FOLDER \
--       -- FOLDER/Rajagopal2016.osim
-- Run as every script is (reconsim run scripts/rajagopal_hamstring_lengths.lua --out
-- DIR) without the model readable, it says on stderr why it cannot read the file and
-- how to give it, and draws the same curves for the shipped 1990 model's hamstrings
-- (SEMIMEM, SEMITEN, BIFEMLH, BIFEMSH over knee_angle -90..0 deg, flexion being
-- negative there) so that the run still shows what the script does; the summary's
-- `model` and `note` say which model the curves are of.
-- Writes into DIR (--out, default "out"):
--   rajagopal_hamstrings_hip0.csv, rajagopal_hamstrings_hip60.csv  (x = knee angle
--       deg; per muscle NAME_length (m), NAME_knee_moment_arm and NAME_hip_moment_arm
--       (m; r = -dL/dq, so the hamstrings' knee moment arms about a flexion-positive
--       knee angle are positive: they flex it))
--   rajagopal_hamstring_lengths.json  (the model used, the note, and per hip angle
--       and muscle the length at the knee's ends and the largest knee moment arm)
--   rajagopal_hamstrings_length.png/.pdf, rajagopal_hamstrings_knee_moment_arm.png/.pdf
--       (the curves at 60 deg of hip flexion with those at 0 deg dashed; drawn only by
--       the reconsim program built with the render layer; docs/plots.md)
local rs = require("reconsim")

local default_file = "../../shared/data/opensim-models/Rajagopal2016.osim"  -- beside the script
local file = arg and arg[1] or default_file

-- Why the model cannot be read, or nil: the sandbox's refusal, or no such file.
local function unreadable(path)
  local ok, handle, why = pcall(io.open, path, "r")
  if not ok then return tostring(handle) end  -- the sandbox refused the path
  if not handle then return "no such file (" .. tostring(why) .. ")" end
  handle:close()
  return nil
end

local setup
local problem = unreadable(file)
if not problem then
  local ok, loaded = pcall(rs.load, file)
  if ok then
    setup = {
      model = loaded, name = "Rajagopal2016", note = "",
      knee = "knee_angle_r", hip = "hip_flexion_r", from = 0, to = 120,
      muscles = {"semimem_r", "semiten_r", "bflh_r", "bfsh_r"},
    }
  else
    problem = tostring(loaded)
  end
end
if not setup then
  local note = "Rajagopal2016.osim could not be read from " .. file .. ": " .. problem ..
               ". Give it with --read FOLDER (and its path after --, unless it is " ..
               default_file .. " beside the script); these are the curves of the shipped " ..
               "1990 model's hamstrings instead."
  io.stderr:write("rajagopal_hamstring_lengths: " .. note .. "\n")
  setup = {
    model = rs.load_default(), name = "lower_limb_1990", note = note,
    knee = "knee_angle", hip = "hip_flexion", from = -90, to = 0,
    muscles = {"SEMIMEM", "SEMITEN", "BIFEMLH", "BIFEMSH"},
  }
end

local m = setup.model
for _, name in ipairs(setup.muscles) do m:muscle(name) end  -- an unknown name fails here

-- One hip angle's sweep of the knee: a CSV of the lengths and moment arms.
local function sweep_knee(hip_degrees)
  m:set(setup.hip, hip_degrees)
  local function over_knee(quantity, about)
    return m:sweep{coordinate = setup.knee, from = setup.from, to = setup.to, step = 2,
                   quantity = quantity, muscles = setup.muscles, moment_coordinate = about}
  end
  local length = over_knee("muscle_tendon_length", setup.knee)
  local knee_arm = over_knee("moment_arm", setup.knee)
  local hip_arm = over_knee("moment_arm", setup.hip)
  -- No summed y column: each muscle has its own.
  local columns = {x = length.x, curves = {}}
  for _, name in ipairs(setup.muscles) do
    columns.curves[name .. "_length"] = length.curves[name]
    columns.curves[name .. "_knee_moment_arm"] = knee_arm.curves[name]
    columns.curves[name .. "_hip_moment_arm"] = hip_arm.curves[name]
  end
  rs.write_csv(string.format("rajagopal_hamstrings_hip%d.csv", hip_degrees), columns)
  local summary = {}
  for _, name in ipairs(setup.muscles) do
    local largest = 0
    for _, r in ipairs(knee_arm.curves[name]) do
      if math.abs(r) > math.abs(largest) then largest = r end
    end
    summary[name] = {
      length_at_from = length.curves[name][1],
      length_at_to = length.curves[name][#length.x],
      largest_knee_moment_arm = largest,
    }
  end
  return summary
end

-- The plots: at 60 deg of hip flexion, with the curves at 0 deg dashed.
local function plot(quantity, file_stem)
  if not rs.plot then return end  -- a build without the render layer
  local spec = {model = m, coordinate = setup.knee, from = setup.from, to = setup.to,
                points = 61, quantity = quantity, muscles = setup.muscles,
                moment_coordinate = setup.knee}
  m:set(setup.hip, 0)
  local straight = rs.plot_data(spec)
  m:set(setup.hip, 60)
  spec.width, spec.height = 900, 600
  spec.title = setup.name .. " hamstrings: " .. quantity .. " over knee flexion, hip 60 deg"
  spec.compare, spec.compare_label = straight, "hip 0 deg"
  spec.files = {file_stem .. ".png", file_stem .. ".pdf"}
  rs.plot(spec)
end

local result = {model = setup.name, note = setup.note, knee = setup.knee, hip = setup.hip,
                muscles = setup.muscles, hip_0 = sweep_knee(0), hip_60 = sweep_knee(60)}
plot("muscle_tendon_length", "rajagopal_hamstrings_length")
plot("moment_arm", "rajagopal_hamstrings_knee_moment_arm")
rs.write_json("rajagopal_hamstring_lengths.json", result)
print(string.format("%s: hamstring lengths and moment arms over %s at %s 0 and 60 deg in %s",
                    setup.name, setup.knee, setup.hip, rs.output_folder()))
