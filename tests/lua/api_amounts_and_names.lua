-- Amounts with their units and names that help: "1.5 cm" makes
-- exactly the model 0.015 makes, a bad unit is a clear error, and an unknown name
-- suggests the closest ones. Run by ctest through `reconsim run`. (The warning
-- for an implausible amount goes to stderr: tests/cli checks it.)
local rs = require("reconsim")

local function fails(message, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, "expected an error mentioning: " .. message)
  assert(tostring(err):find(message, 1, true), "got: " .. tostring(err))
end

-- Each edit with a unit string gives the same model, bit for bit, as the SI number.
local function same_model(edit_numbers, edit_units, muscles)
  local a, b = rs.load_default(), rs.load_default()
  edit_numbers(a)
  edit_units(b)
  assert(a:procedure() == b:procedure(), a:procedure() .. "\n---\n" .. b:procedure())
  for _, name in ipairs(muscles) do
    local x, y = a:muscle(name), b:muscle(name)
    assert(x.tendon_slack_length == y.tendon_slack_length, name .. " tendon")
    assert(x.optimal_fiber_length == y.optimal_fiber_length, name .. " fibers")
    assert(x:length() == y:length(), name .. " length")
  end
end

same_model(function(m) m:lengthen_tendon("SOL", 0.015) end,
           function(m) m:lengthen_tendon("SOL", "1.5 cm") end, {"SOL"})
same_model(function(m) m:lengthen_tendon("SOL", 0.015) end,
           function(m) m:lengthen_tendon("SOL", "15 mm") end, {"SOL"})
same_model(function(m) m:shorten_tendon("GRA", 0.02) end,
           function(m) m:shorten_tendon("GRA", "2cm") end, {"GRA"})
same_model(function(m) m:shorten_tendon("GRA", 0.02) end,
           function(m) m:shorten_tendon("GRA", "0.02 m") end, {"GRA"})
same_model(function(m) m:change_fiber_length("SOL", -0.005) end,
           function(m) m:change_fiber_length("SOL", "-5 mm") end, {"SOL"})

local cut = {segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}, moving = "distal",
             bones = false, name = "distal_femur", joint = "derotation"}
local function osteotomy(translate, angle)
  return function(m)
    local spec = {}
    for k, v in pairs(cut) do spec[k] = v end
    spec.translate = translate
    spec.rotate = {axis = {0, 1, 0}, angle = angle, pivot = {0, -0.3, 0}}
    m:set("knee_angle", -30)
    m:osteotomy(spec)
  end
end
same_model(osteotomy({0, -0.005, 0.002}, 20), osteotomy({0, "-5 mm", "2 mm"}, "20 deg"),
           {"VASMED", "AMAG3"})
same_model(osteotomy({0, 0, 0}, math.deg(0.35)), osteotomy({0, 0, 0}, "0.35 rad"),
           {"VASMED", "AMAG3"})

-- Bad amounts are errors that say what is wanted, and change nothing.
local m = rs.load_default()
local before = m:procedure()
fails("unknown unit 'inch' (use m, cm or mm)", m.lengthen_tendon, m, "SOL", "1 inch")
fails("has no unit", m.lengthen_tendon, m, "SOL", "0.01")
fails("is not an amount such as \"1.5 cm\"", m.lengthen_tendon, m, "SOL", "cm")
fails("unknown unit 'deg' (use m, cm or mm)", m.change_fiber_length, m, "SOL", "5 deg")
fails("is not a finite amount", m.lengthen_tendon, m, "SOL", "inf cm")
fails("expected a number (metres) or an amount with its unit", m.lengthen_tendon, m, "SOL", {})
fails("unknown unit 'mm' (use deg or rad)", m.osteotomy, m,
      {segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}, bones = false,
       rotate = {axis = {0, 1, 0}, angle = "5 mm"}})
fails("translate must be a table of 3 lengths", m.osteotomy, m,
      {segment = "femur", point = {0, -0.3, 0}, normal = {0, 1, 0}, bones = false,
       translate = "5 mm"})
assert(m:procedure() == before, "a rejected amount changed the model")

-- Unknown names suggest the closest ones; a case slip says names are case-sensitive.
fails("unknown muscle 'soleus' (did you mean", m.muscle, m, "soleus")
fails("unknown muscle 'sol' (names are case-sensitive: did you mean 'SOL'?)", m.muscle, m, "sol")
fails("unknown muscle 'SEMIMEN' (did you mean 'SEMIMEM'", m.lengthen_tendon, m, "SEMIMEN", 0.01)
fails("unknown coordinate 'Knee_Angle' (names are case-sensitive: did you mean 'knee_angle'?)",
      m.set, m, "Knee_Angle", 10)
fails("unknown coordinate 'kneeangle' (did you mean 'knee_angle'?)", m.get, m, "kneeangle")
local group = m:groups()[1]
fails("unknown muscle group '" .. group:upper() .. "' (names are case-sensitive: did you mean '"
      .. group .. "'?)", m.group, m, group:upper())
fails("unknown segment 'Femur' (names are case-sensitive: did you mean 'femur'?)", m.osteotomy, m,
      {segment = "Femur", point = {0, -0.3, 0}, normal = {0, 1, 0}, bones = false})
-- Nothing close: no suggestion, just the name.
local ok, err = pcall(m.muscle, m, "XYZZY_PLUGH")
assert(not ok and not tostring(err):find("did you mean", 1, true), tostring(err))
