-- rs.render and rs.animate as a script uses them, with no display of its own (the
-- program starts a private X server). Run by ctest through `reconsim run`.
local rs = require("reconsim")
local out = arg[1]

local function read(path)
  local f = assert(io.open(path, "rb"))
  local bytes = f:read("a")
  f:close()
  return bytes
end

local function fails(message, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, "expected an error mentioning: " .. message)
  assert(tostring(err):find(message, 1, true), "got: " .. tostring(err))
end

local m = rs.load_default()
m:set{ankle_angle = 10}  -- dorsiflexed: the soleus pulls
local function picture(name)
  return rs.render{model = m, file = out .. "/" .. name .. ".png", view = "lateral",
                   width = 320, height = 240, color_by = "force"}
end

local pre = picture("pre")
assert(pre:sub(-7) == "pre.png", pre)
assert(read(pre):sub(2, 4) == "PNG", "not a PNG")
m:lengthen_tendon("SOL", 0.02)
local post = picture("post")
m:undo()
local again = picture("pre_again")
assert(read(pre) == read(again), "the same model and pose drew different images")
assert(read(pre) ~= read(post), "lengthening the soleus tendon changed nothing in the image")

-- Every view and color mode draws.
for _, view in ipairs({"anterior", "posterior", "medial", "superior", "inferior", "fitted"}) do
  rs.render{model = m, file = out .. "/view_" .. view .. ".png", view = view, width = 64, height = 48}
end
for _, mode in ipairs({"group", "activation", "fiber_length"}) do
  rs.render{model = m, file = out .. "/color_" .. mode .. ".png", color_by = mode, width = 64,
            height = 48, wireframe = true}
end

-- A sweep of the knee as numbered frames.
local frames = rs.animate{model = m, coordinate = "knee_angle", from = 0, to = -90, frames = 3,
                          out = out .. "/knee", width = 64, height = 48}
assert(#frames == 3, "frames: " .. #frames)
assert(read(frames[1]) ~= read(frames[3]), "the knee did not move")

-- Bad arguments.
local file = out .. "/bad.png"
fails("unknown key 'colour'", rs.render, {model = m, file = file, colour = "force"})
fails("needs model", rs.render, {file = file})
fails("needs file", rs.render, {model = m})
fails("reconsim.Model expected", rs.render, {model = 3, file = file})
fails("is not allowed", rs.render, {model = m, file = "/etc/reconsim.png"})
fails("view", rs.render, {model = m, file = file, view = "sideways"})
fails("width must be an integer", rs.render, {model = m, file = file, width = "wide"})
fails("NOPE", rs.render, {model = m, file = file, highlight = {"NOPE"}})
fails("hide_wraps: unknown segment 'femr'", rs.render,
      {model = m, file = file, hide_wraps = {"femr"}})
fails("show_wraps", rs.render, {model = m, file = file, show_wraps = "yes"})
-- Wrap options the model has segments for draw (the 1990 model has no wraps).
rs.render{model = m, file = out .. "/no_wraps.png", width = 64, height = 48, show_wraps = false,
          hide_wraps = {"femur"}}
fails("unknown coordinate 'elbow'", rs.animate, {model = m, coordinate = "elbow", from = 0, to = 1,
                                                  out = out .. "/elbow"})
fails("needs from", rs.animate, {model = m, coordinate = "knee_angle", out = out .. "/k"})
assert(not io.open(file, "rb"), "a failed render left a file")
