-- Wraps from a script run by `reconsim run` on the shipped 1990 model, which has no
-- wrap surfaces: the reading functions give empty lists, every edit names what is
-- missing, and no refused edit enters the procedure. (The edits on a model with wraps
-- are tested in tests/script/test_lua_wraps.cpp.) Run by ctest.
local rs = require("reconsim")

local function expect_error(words, f, ...)
  local ok, message = pcall(f, ...)
  assert(not ok, "expected an error with " .. words)
  assert(tostring(message):find(words, 1, true), tostring(message))
end

local m = rs.load_default()
assert(type(m:wrap_objects()) == "table" and #m:wrap_objects() == 0)
local sol = m:muscle("SOL")
assert(type(sol:wraps()) == "table" and #sol:wraps() == 0)
m:set{ankle_angle = 20}
assert(#sol:active_wraps() == 0)

local none = "unknown wrap object 'TRI' (the model has no wrap objects)"
expect_error(none, m.wrap_object, m, "TRI")
expect_error(none, m.add_wrap, m, "SOL", {object = "TRI", method = "midpoint", range = {1, 2},
                                          position = 1})
expect_error(none, m.remove_wrap, m, "SOL", "TRI")
expect_error(none, m.set_wrap_size, m, "TRI", {radius = 0.02})
expect_error(none, m.set_wrap_placement, m, "TRI", {translation = {0, 0, 0}})
expect_error(none, m.set_wrap_quadrant, m, "TRI", "-y")
expect_error(none, m.set_wrap_active, m, "TRI", false)
expect_error("unknown key 'radus' (did you mean 'radius'?)", m.set_wrap_size, m, "TRI",
             {radus = 0.02})
expect_error("Muscle:wraps is a method", sol.wraps)
assert(not m:procedure():find("wrap"), m:procedure())
