-- rs.plot_data with muscles = {...}, sum = true: one curve, the sum of the listed
-- muscles' own curves, labelled "A + B + C". Run by ctest
-- through `reconsim run`.
local rs = require("reconsim")
local m = rs.load_default()
m:set("knee_angle", -20)

local spec = {model = m, coordinate = "ankle_angle", from = -20, to = 30, points = 26,
              muscles = {"SOL", "MEDGAS", "LATGAS"}}
local each = rs.plot_data(spec)
spec.sum = true
local summed = rs.plot_data(spec)

assert(#each.curves == 3, "one curve per muscle")
assert(#summed.curves == 1, "one summed curve, not " .. #summed.curves)
assert(summed.curves[1].label == "SOL + MEDGAS + LATGAS", summed.curves[1].label)
for i = 1, #summed.curves[1].y do
  local sum = each.curves[1].y[i] + each.curves[2].y[i] + each.curves[3].y[i]
  assert(math.abs(summed.curves[1].y[i] - sum) <= 1e-12 * math.max(1, math.abs(sum)),
         string.format("point %d: %.17g vs %.17g", i, summed.curves[1].y[i], sum))
  assert(summed.curves[1].x[i] == each.curves[1].x[i], "same x")
end

-- The same as Model:moment with the list, at each point.
local at = rs.plot_data{model = m, coordinate = "ankle_angle", from = 10, to = 11, points = 2,
                        muscles = {"SOL", "MEDGAS", "LATGAS"}, sum = true}
m:set("ankle_angle", 10)
local moment = m:moment("ankle_angle", {"SOL", "MEDGAS", "LATGAS"})
assert(math.abs(at.curves[1].y[1] - moment) <= 1e-9 * math.max(1, math.abs(moment)),
       string.format("%.17g vs Model:moment %.17g", at.curves[1].y[1], moment))

local ok, err = pcall(rs.plot_data, {model = m, coordinate = "ankle_angle", groups = {"ankle_pf"},
                                     sum = true})
assert(not ok and tostring(err):find("sum = true adds up muscles", 1, true), tostring(err))
