-- rs.plot and rs.plot_data as a script uses them (docs/plots.md), with DISPLAY
-- unset (ctest clears it): the program draws through its own private X server.
-- Run by ctest through `reconsim run`.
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

local function be32(s, at)
  local a, b, c, d = s:byte(at, at + 3)
  return ((a * 256 + b) * 256 + c) * 256 + d
end

local m = rs.load_default()
m:set{knee_angle = 0}
local spec = {model = m, coordinate = "ankle_angle", from = -30, to = 20, points = 51,
              quantity = "tendon_force", muscles = {"SOL"}, groups = "ankle_pf"}

-- The curves: degrees on x, the engine's values on y.
local pre = rs.plot_data(spec)
assert(pre.x_label == "ankle_angle (deg)", pre.x_label)
assert(pre.y_label == "tendon force (N)", pre.y_label)
assert(#pre.curves == 2 and pre.curves[1].label == "SOL" and pre.curves[2].label == "ankle_pf")
local sol = pre.curves[1]
assert(#sol.x == 51 and sol.x[1] == -30 and sol.x[51] == 20, "x range")
m:set{ankle_angle = sol.x[11]}
-- (the angle goes through degrees and back: equal but for rounding)
local force = m:muscle("SOL"):force()
assert(math.abs(sol.y[11] - force) <= 1e-9 * force, "SOL's force at " .. sol.x[11])
m:set{ankle_angle = 0}

-- Pre and post in one plot, every format.
m:lengthen_tendon("SOL", 0.01)
spec.files = {out .. "/post.png", out .. "/post.svg", out .. "/post.pdf", out .. "/post.csv"}
spec.width, spec.height = 480, 320
spec.compare, spec.compare_label = pre, "pre"
local post = rs.plot(spec)
assert(#post.curves == 2 and not post.curves[1].snapshot, "rs.plot returns the live curves")
local lower = 0
for i = 1, #sol.y do
  assert(post.curves[1].y[i] <= sol.y[i], "a longer tendon pulls less")
  if post.curves[1].y[i] < sol.y[i] then lower = lower + 1 end
end
assert(lower > 0, "lengthening the tendon changed nothing")

local png = read(out .. "/post.png")
assert(png:sub(2, 4) == "PNG" and png:sub(13, 16) == "IHDR", "not a PNG")
assert(be32(png, 17) == 480 and be32(png, 21) == 320, "PNG size")
local svg = read(out .. "/post.svg")
assert(svg:find("<svg", 1, true) and svg:find("SOL (pre)", 1, true), "SVG without the legend")
assert(read(out .. "/post.pdf"):sub(1, 5) == "%PDF-", "not a PDF")
local csv = read(out .. "/post.csv")
local header = csv:match("^[^\n]*")
assert(header == "ankle_angle (deg),SOL,ankle_pf,SOL (pre),ankle_pf (pre)", header)
local first = csv:match("\n([^\n]*)")
assert(first:match("^%-30,") and tonumber(first:match(",([^,]*)")) == post.curves[1].y[1], first)

-- Several snapshots by name; the moment of a group about another coordinate.
rs.plot{model = m, coordinate = "knee_angle", from = -90, to = 0, groups = "knee_bend", members = true,
        quantity = "moment_arm", moment_coordinate = "hip_flexion", file = out .. "/arms.csv",
        snapshots = {a = rs.plot_data{model = m, coordinate = "knee_angle", muscles = "RF"}}}
assert(read(out .. "/arms.csv"):match("^[^\n]*"):find("RF (a)", 1, true), "snapshot a")

-- Bad arguments.
local file = out .. "/bad.png"
fails("unknown key 'colour'", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF",
                                           file = file, colour = "red"})
fails("needs model", rs.plot_data, {coordinate = "knee_angle", muscles = "RF"})
fails("needs coordinate", rs.plot_data, {model = m, muscles = "RF"})
fails("unknown coordinate 'elbow'", rs.plot_data, {model = m, coordinate = "elbow", muscles = "RF"})
fails("unknown quantity 'power'", rs.plot_data, {model = m, coordinate = "knee_angle", muscles = "RF",
                                                 quantity = "power"})
fails("unknown muscle 'NOPE'", rs.plot_data, {model = m, coordinate = "knee_angle", muscles = "NOPE"})
fails("needs muscles", rs.plot_data, {model = m, coordinate = "knee_angle"})
fails("backwards", rs.plot_data, {model = m, coordinate = "knee_angle", from = 0, to = -90,
                                  muscles = "RF"})
fails("points", rs.plot_data, {model = m, coordinate = "knee_angle", muscles = "RF", points = 1})
fails("needs file", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF"})
fails(".png, .svg, .pdf or .csv", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF",
                                            file = out .. "/bad.jpg"})
fails("is not allowed", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF",
                                  file = "/etc/reconsim.png"})
fails("compare must be a table", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF",
                                           file = file, compare = 3})
fails("y values", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF", file = file,
                            compare = {curves = {{label = "x", x = {1, 2}, y = {1}}}}})
fails("compare_label without compare", rs.plot, {model = m, coordinate = "knee_angle", muscles = "RF",
                                                 file = file, compare_label = "pre"})
local f = io.open(file, "rb")
assert(f == nil, "a failed rs.plot left a file")
