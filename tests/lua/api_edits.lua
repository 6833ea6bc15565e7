-- The surgical edits, undo and redo, and the procedure, as a script uses them.
local rs = require("reconsim")
local m = rs.load_default()
local out = arg[1]

local sol = m:muscle("SOL")
local slack, force = sol.tendon_slack_length, sol:force()
m:lengthen_tendon("SOL", 0.01)
assert(math.abs(sol.tendon_slack_length - (slack + 0.01)) < 1e-15)
assert(sol:force() < force, "a longer tendon lowers the soleus force at the anatomical pose")
m:undo()
assert(sol.tendon_slack_length == slack and sol:force() == force)
m:redo()
assert(math.abs(sol.tendon_slack_length - (slack + 0.01)) < 1e-15)

-- A tenotomy removes a muscle from every moment, reversibly.
local gra = m:muscle("GRA")
assert(gra:force() > 0)
m:tenotomy("GRA")
assert(gra:force() == 0 and gra:moment("knee_angle") == 0 and gra:length() > 0)
m:reverse_tenotomy("GRA")
assert(gra:force() > 0)

-- A transfer: the tibialis posterior's insertion moves to the dorsum of the foot.
local pf_before = m:moment("ankle_angle", {"TIBPOST"})
m:transfer("TIBPOST", {segment = "calcn", point = {0.1, 0.03, 0.0}})
assert(m:moment("ankle_angle", {"TIBPOST"}) ~= pf_before)
m:restore_muscle("TIBPOST")
assert(m:moment("ankle_angle", {"TIBPOST"}) == pf_before)

-- Setting a coordinate is an edit: the pose changes, undo brings it back, and the
-- procedure records it (m:set only moves the pose and is not recorded).
m:set("knee_angle", -10)
local edits_before = m:procedure()
m:set_coordinate("knee_angle", -45)
assert(m:get("knee_angle") == -45)
assert(m:procedure():find('m:set_coordinate("knee_angle", -45)', 1, true))
m:undo()
assert(m:get("knee_angle") == 0, "undo returns to the model's own value of the coordinate")
assert(m:procedure() == edits_before)
m:redo()
assert(m:get("knee_angle") == -45)
m:set("knee_angle", 0)
assert(m:procedure():find('m:set_coordinate("knee_angle", -45)', 1, true), "m:set is not an edit")

-- Removing a muscle takes it out of the model and its group's moment.
local bend = m:moment("knee_angle", "knee_bend")
m:remove_muscle("BIFEMSH")
local names = table.concat(m:muscles(), " ")
assert(not names:find("BIFEMSH"), names)
assert(m:moment("knee_angle", "knee_bend") ~= bend)
m:undo()
assert(m:moment("knee_angle", "knee_bend") == bend)
m:redo()

-- The procedure replays the edits on the original model.
local text = m:procedure()
assert(text:find('m:lengthen_tendon("SOL", 0.01)', 1, true), text)
m:save_procedure(out .. "/procedure.lua")
local fresh = rs.load_default()
assert(load(text, "=procedure", "t", setmetatable({m = fresh}, {__index = _G})))()
assert(fresh:procedure() == text)
assert(fresh:muscle("SOL").tendon_slack_length == sol.tendon_slack_length)
