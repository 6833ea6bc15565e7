-- What a script knows of its own run: relative writes land in the output folder,
-- rs.output_folder() names it, and rs.document() is there only under a host.
-- Run by ctest through `reconsim run`.
local rs = require("reconsim")

local folder = rs.output_folder()
assert(folder:sub(1, 1) == "/", "the output folder is absolute: " .. folder)
rs.write_json("run/relative.json", {answer = 42})
local f = assert(io.open(folder .. "/run/relative.json"))
assert(f:read("a") == '{"answer":42}\n')
f:close()
-- A relative read starts beside the script, not in the output folder.
assert(io.open("run/relative.json") == nil, "a relative read starts beside the script")
assert(not pcall(io.lines, "run/relative.json"))

local ok, message = pcall(rs.document)
assert(not ok and message:find("no document is open", 1, true), message)

-- A saved procedure is a script of its own: dofile() of it gives the model.
local m = rs.load_default()
m:lengthen_tendon("SOL", 0.01)
m:save_procedure("run/procedure.lua")
local replayed = dofile(folder .. "/run/procedure.lua")
assert(replayed:procedure() == m:procedure())
assert(replayed:muscle("SOL").tendon_slack_length == m:muscle("SOL").tendon_slack_length)
