-- Every kind of bad argument gives a Lua error with a clear message, and leaves
-- the model as it was. Run by ctest through `reconsim run`.
local rs = require("reconsim")
local m = rs.load_default()
local before = m:procedure()

local function fails(message, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, "expected an error mentioning: " .. message)
  assert(tostring(err):find(message, 1, true), "got: " .. tostring(err))
end

-- Unknown names.
fails("unknown muscle 'NOPE'", m.muscle, m, "NOPE")
fails("unknown coordinate 'kneeangle'", m.set, m, "kneeangle", 1)
fails("unknown coordinate 'x'", m.get, m, "x")
fails("unknown muscle group 'nogroup'", m.moment, m, "ankle_angle", "nogroup")
fails("unknown muscle group 'nogroup'", m.group, m, "nogroup")
fails("unknown quantity 'speed'", m.sweep, m, {coordinate = "ankle_angle", from = 0, to = 10,
                                               step = 1, muscles = {"SOL"}, quantity = "speed"})
-- Wrong types.
fails("number expected", m.set, m, "knee_angle", "abc")
fails("muscles[2] must be a name", m.moment, m, "ankle_angle", {"SOL", 3})
-- A method called with '.' gets its first argument as the object: say how to call it.
fails("call it as m:set(...), with ':'", m.set, 42, "knee_angle", 1)
fails("call it as m:lengthen_tendon(...)", function() m.lengthen_tendon("SOL", 0.01) end)
fails("call it as muscle:moment_arm(...)", function()
  local sol = m:muscle("SOL")
  return sol.moment_arm("ankle_angle")
end)
fails("must be a number", function() m:muscle("SOL").max_force = "strong" end)
fails("cannot be set", function() m:muscle("SOL").color = 1 end)
fails("no field or method 'colour'", function() return m:muscle("SOL").colour end)
fails("needs a number 'step'", m.sweep, m,
      {coordinate = "ankle_angle", from = 0, to = 10, muscles = {"SOL"}})
fails("must be a table of 3 numbers", m.move_point, m, "SOL", 1, {1, 2})
-- Out-of-range values.
fails("outside its range [-90, 0]", m.set, m, "knee_angle", 30)
fails("tendon_slack_length must be positive", function() m:muscle("SOL").tendon_slack_length = -1 end)
fails("activation must be in [0, 1]", function() m:muscle("SOL").activation = 2 end)
fails("pennation_angle must be in [0, 90) degrees", function() m:muscle("SOL").pennation_angle = 95 end)
-- A backward or empty range says which way the coordinate's sign runs.
fails("the range from 0 deg to -10 deg runs backwards; give from < to: ankle_angle runs from " ..
      "-40 deg (plantarflexion: ankle_pf) to 33 deg (dorsiflexion: ankle_df)",
      m.sweep, m, {coordinate = "ankle_angle", from = 0, to = -10, step = 1, muscles = {"SOL"}})
fails("the range from -30 deg to -30 deg is empty", m.sweep, m,
      {coordinate = "knee_angle", from = -30, to = -30, step = 1, muscles = {"SOL"}})
fails("knee_angle runs from -90 deg (flexion: knee_bend) to 0 deg (extension: knee_ext)", m.sweep,
      m, {coordinate = "knee_angle", from = 0, to = -90, step = 1, muscles = {"RF"}})
-- Misspelt and renamed keys.
fails("Model:sweep: unknown key 'corod' (did you mean 'coordinate'?); it takes coordinate, from, " ..
      "to, step, quantity, muscles, group, moment_coordinate",
      m.sweep, m, {corod = "knee_angle", from = -90, to = 0, step = 1, muscles = {"RF"}})
fails("Model:sweep: 'coord' is now 'coordinate' (Lua API 0.5.0)", m.sweep, m,
      {coord = "knee_angle", from = -90, to = 0, step = 1, muscles = {"RF"}})
fails("Model:sweep: 'moment_coord' is now 'moment_coordinate'", m.sweep, m,
      {coordinate = "knee_angle", moment_coord = "hip_flexion", from = -90, to = 0, step = 1,
       muscles = {"RF"}})
fails("Model:add_point: a value without a name", m.add_point, m, "SOL", 1, {"tibia"})
fails("Model:transfer takes a table {segment, point, points, positions}, not string",
      m.transfer, m, "SOL", "calcn")
fails("SOL", m.shorten_tendon, m, "SOL", 1.0)        -- the slack length would be negative
fails("nothing to undo", m.undo, m)
fails("nothing to redo", m.redo, m)

fails("outside its range [-90, 0] degrees", m.set_coordinate, m, "knee_angle", 30)
fails("unknown coordinate 'kneeangle'", m.set_coordinate, m, "kneeangle", 1)
fails("number expected", m.set_coordinate, m, "knee_angle", "abc")
fails("unknown muscle 'NOPE'", m.remove_muscle, m, "NOPE")
fails("string expected", m.remove_muscle, m, {})

-- Nothing above changed the model.
assert(m:procedure() == before, "a failed call changed the model")

-- Use after removal: a handle to a removed muscle says so, for every field and
-- method, and works again once undo puts the muscle back.
local gra = m:muscle("GRA")
local force = gra:force()
m:remove_muscle("GRA")
fails("GRA is no longer in the model", function() return gra.max_force end)
fails("GRA is no longer in the model", function() gra.max_force = 100 end)
fails("GRA is no longer in the model", function() return gra:force() end)
fails("GRA is no longer in the model", function() return gra:moment_arm("knee_angle") end)
fails("GRA is no longer in the model", function() return gra:length() end)
assert(tostring(gra) == "reconsim.Muscle(GRA, removed)", tostring(gra))
fails("unknown muscle 'GRA'", m.muscle, m, "GRA")
fails("unknown muscle 'GRA'", m.lengthen_tendon, m, "GRA", 0.01)
fails("unknown muscle 'GRA'", m.moment, m, "knee_angle", {"GRA"})
for _, name in ipairs(m:muscles()) do assert(name ~= "GRA", "GRA still listed") end
m:undo()
assert(gra:force() == force, "the restored muscle differs")
assert(tostring(gra) == "reconsim.Muscle(GRA)", tostring(gra))
assert(m:procedure() == before, "undo did not restore the model")
