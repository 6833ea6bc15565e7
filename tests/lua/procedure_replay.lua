-- Random sequences of edits: undo gives back the original, and the procedure,
-- replayed on a fresh model, reproduces the edited one (its own procedure and its
-- saved files are the same). Run by ctest through `reconsim run`.
local rs = require("reconsim")
local out = arg[1]
math.randomseed(1990)

local muscles = {"SOL", "MEDGAS", "RF", "TIBPOST", "GRA", "SEMITEN", "VASLAT", "TIBANT"}
local edits = {
  function(m, mu) m:lengthen_tendon(mu, math.random() * 0.02) end,
  function(m, mu) m:shorten_tendon_percent(mu, math.random() * 10) end,
  function(m, mu) m:change_fiber_length_percent(mu, math.random() * 20 - 10) end,
  function(m, mu) m:muscle(mu).max_force = 100 + math.random() * 2000 end,
  function(m, mu) m:muscle(mu).pennation_angle = math.random() * 30 end,
  function(m, mu) m:tenotomy(mu) end,
  function(m, mu) m:transfer(mu, {segment = "calcn", point = {0.1 * math.random(), 0.02, 0}}) end,
  function(m, mu) m:move_point(mu, 1, {0.01 * math.random(), -0.1, 0.02}) end,
  function(m, mu) m:set_joint_constant("knee", "tz", 1, 0.001 * math.random()) end,
  function(m, mu) m:restore_muscle(mu) end,
  function(m, mu) m:set_coordinate("knee_angle", -90 * math.random()) end,
  function(m, mu) m:set_coordinate("hip_flexion", math.random(-30, 90)) end,
  function(m, mu) if math.random() < 0.3 then m:remove_muscle(mu) else error("skip") end end,
}

local function replay(text)
  local fresh = rs.load_default()
  local chunk = assert(load(text, "=procedure", "t", setmetatable({m = fresh}, {__index = _G})))
  chunk()
  return fresh
end

local function read(path)
  local f = assert(io.open(path))
  local text = f:read("a")
  f:close()
  return text
end

local original = rs.load_default():procedure()
for sequence = 1, 1000 do
  local m = rs.load_default()
  local count = 0
  for _ = 1, math.random(1, 6) do
    local ok = pcall(edits[math.random(#edits)], m, muscles[math.random(#muscles)])
    if ok then count = count + 1 end
  end
  local text = m:procedure()
  local again = replay(text)
  assert(again:procedure() == text, "replay differs in sequence " .. sequence)
  if sequence % 100 == 0 then  -- also the saved files, byte for byte
    m:save(out .. "/a", "m")
    again:save(out .. "/b", "m")
    assert(read(out .. "/a/m.msl") == read(out .. "/b/m.msl"), "muscle files differ")
    assert(read(out .. "/a/m.jnt") == read(out .. "/b/m.jnt"), "joint files differ")
  end
  for _ = 1, count do m:undo() end
  assert(m:procedure() == original, "undo did not return to the original")
  assert(not pcall(m.undo, m), "nothing should be left to undo")
end
