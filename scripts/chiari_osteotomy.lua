-- Chiari pelvic osteotomy: chapter 6 of Delp 1990 (section 6.3.1's surgical model).
--
-- The pelvis is cut from the lateral surface of the ilium at the superior margin of
-- the acetabulum, the cut directed medially and superiorly; the distal fragment (the
-- acetabulum and with it the hip joint and the whole leg, and the pubis and ischium)
-- is displaced medially under the proximal ilium. Three parameters (Figure 6.1):
--   ang  angulation of the cut above the horizontal, in the frontal plane (degrees);
--   dis  medial displacement of the distal fragment along the cut, in the frontal
--        plane (metres; the fragment slides up the cut as it goes medially);
--   rot  internal rotation of the distal fragment about a vertical axis through the
--        sacroiliac joint (degrees).
-- The proximal fragment stays fixed (section 6.3.1), so the abductor origins stay and
-- the hip joint centre and the insertions on the femur move with the fragment.
--
-- Geometry, in the pelvis frame (X anterior, Y superior, Z lateral; the frontal plane
-- is Y-Z). The cut's trace in the frontal plane runs medially and up, along
-- (0, sin ang, -cos ang); the plane holds that line and the anterior axis X, so its
-- normal is (0, cos ang, sin ang) (ang = 0: a horizontal cut, normal up). The
-- fragment's repositioning is x_pelvis = R_y(rot) (x - SI) + SI + dis (0, sin ang,
-- -cos ang): positive rotation about +Y turns the front of the fragment medially,
-- internal rotation on this right side.
--
-- Abductors (section 6.3.2): gluteus medius GMED1-3 (anterior, middle, posterior
-- compartments), gluteus minimus GMIN1-3 and tensor fasciae latae TFL. The moment is
-- the active moment (passive force was not included in the chapter's analysis) about
-- hip_adduction, with its sign turned so that abduction is positive, at full
-- activation; hip flexion, rotation and knee at 0. Hip abduction -14..46 deg, step 2:
-- 31 angles over section 6.3.3's range (15 deg of adduction to 45 of abduction),
-- shifted by one degree so that they hold the anatomical position, 0.
--
-- Run: reconsim run scripts/chiari_osteotomy.lua --out DIR [-- ANG DIS ROT]
-- (the example technique; default 30 deg, 0.015 m, 10 deg).
-- Writes into DIR (--out, default "out"):
--   chiari_pre.csv, chiari_post.csv  x = hip abduction (deg), y = abductor moment of
--       the seven (N m, abduction positive), curves = each muscle's
--   chiari_family_angulation.csv, chiari_family_displacement.csv,
--   chiari_family_rotation.csv  Figure 6.5's families: x = hip abduction, y = the
--       presurgery abductor moment, curves = the postsurgery moment for each value of
--       one parameter, the other two at the example technique's values
--   chiari_osteotomy.json  landmarks, the example technique (moments at 0, 20 and
--       40 deg of abduction pre and post), the sweep (for every technique of the grid:
--       the abductor and gluteus medius moments at the anatomical position, pre and
--       post, and the change in percent), the example's procedure text
--   chiari_pre.png/.pdf, chiari_post.png/.pdf  the abductors' moments about
--       hip_adduction (adduction positive, so abduction moments are negative), post
--       with pre dashed (render layer only; docs/plots.md)
local rs = require("reconsim")

-- Path points of the pelvis segment that lie on the sacrum or the lumbar spine (the
-- origins of GMAX3, PERI and PSOAS): the cut stops at the sciatic notch and the inner
-- wall of the pelvis and never reaches them, but the infinite cutting plane passes
-- above them at steep angulations; they are put back on the fixed pelvis.
local SPINE_POINTS = {{"GMAX3", 1, {-0.1556, -0.0314, 0.0058}},
                      {"PERI", 1, {-0.1396, 0.0003, 0.0235}},
                      {"PSOAS", 1, {-0.0647, 0.0887, 0.0289}}}

local ABDUCTORS = {"GMED1", "GMED2", "GMED3", "GMIN1", "GMIN2", "GMIN3", "TFL"}
local GMED = {GMED1 = true, GMED2 = true, GMED3 = true}
local ABDUCTION = {from = -14, to = 46, step = 2}  -- hip abduction, degrees

-- The example technique (arguments 2-4 override it).
local example = {ang = tonumber(arg[1]) or 30, dis = tonumber(arg[2]) or 0.015,
                 rot = tonumber(arg[3]) or 10}
-- The sweep's grid: a modest one (bench/bench_osteotomy.cpp runs the 11 x 7 x 7 grid).
local GRID = {ang = {0, 10, 20, 30, 40, 50}, dis = {0, 0.01, 0.02, 0.03},
              rot = {0, 10, 20, 30}}

local m = rs.load_default()

-- Landmarks, pelvis frame (metres): the model's markers (the model's README gives
-- each one's source or estimate), read before any cut.
-- The hip joint centre: the hip joint's translation, pelvis -> femur.
local HIP_CENTRE = m:marker("hip_centre").position
-- The start of the cut, on the lateral surface of the ilium just above the superior
-- margin of the acetabulum, at the hip centre's x.
local CUT_POINT = m:marker("acetabular_roof").position
-- The right sacroiliac joint, between the ilium's auricular surface and the sacrum.
local SACROILIAC = m:marker("r_sacroiliac").position

local function anatomical()
  m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0,
        ankle_angle = 0, subtalar_angle = 0, mtp_angle = 0}
end

local function signed_side(point, normal)
  local s = 0
  for i = 1, 3 do s = s + (point[i] - CUT_POINT[i]) * normal[i] end
  return s
end

-- Cuts and repositions for one technique; returns the number of edits made (to undo).
local function osteotomy(t)
  local a = math.rad(t.ang)
  local normal = {0, math.cos(a), math.sin(a)}
  m:osteotomy{segment = "pelvis", point = CUT_POINT, normal = normal, moving = "distal",
              translate = {0, t.dis * math.sin(a), -t.dis * math.cos(a)},
              rotate = {axis = {0, 1, 0}, angle = t.rot, pivot = SACROILIAC},
              name = "pelvis_distal", joint = "chiari"}
  local edits = 1
  -- The hip centre is below the plane: points on the negative side move.
  for _, p in ipairs(SPINE_POINTS) do
    if signed_side(p[3], normal) < 0 then
      m:set_point_segment(p[1], p[2], "pelvis")
      edits = edits + 1
    end
  end
  return edits
end

-- The abductors' moments over hip abduction: x ascending abduction, abduction positive.
local function abductor_curves()
  anatomical()
  local s = m:sweep{coord = "hip_adduction", from = -ABDUCTION.to, to = -ABDUCTION.from,
                    step = ABDUCTION.step, quantity = "active_moment", muscles = ABDUCTORS}
  local n = #s.x
  local r = {x = {}, y = {}, curves = {}}
  for _, mu in ipairs(ABDUCTORS) do r.curves[mu] = {} end
  r.gmed = {}
  for i = 1, n do
    local j = n + 1 - i
    r.x[i] = -s.x[j]
    r.y[i] = -s.y[j]
    local g = 0
    for _, mu in ipairs(ABDUCTORS) do
      r.curves[mu][i] = -s.curves[mu][j]
      if GMED[mu] then g = g + r.curves[mu][i] end
    end
    r.gmed[i] = g
  end
  return r
end

local function at(curves, abduction)
  for i = 1, #curves.x do
    if curves.x[i] == abduction then
      return {abductors = curves.y[i], gluteus_medius = curves.gmed[i]}
    end
  end
  error("no point at " .. abduction .. " deg of abduction")
end

local function write(file, curves)
  rs.write_csv("" .. file, {x = curves.x, y = curves.y, curves = curves.curves})
end

-- The abductors' moments about hip_adduction as the plot maker draws them.
local pre_plot
local function plot(tag)
  if not rs.plot then return end  -- a build without the render layer
  anatomical()
  local p = rs.plot{model = m, coord = "hip_adduction", from = -ABDUCTION.to,
                    to = -ABDUCTION.from, points = 31, quantity = "active_moment",
                    muscles = ABDUCTORS, width = 900, height = 600,
                    title = "Chiari osteotomy, " .. tag .. "-operative: hip abductors "
                        .. "(abduction moments are negative)",
                    compare = pre_plot, compare_label = pre_plot and "pre" or nil,
                    files = {"chiari_" .. tag .. ".png",
                             "chiari_" .. tag .. ".pdf"}}
  pre_plot = pre_plot or p
end

local function percent(post, pre) return 100 * (post - pre) / pre end

-- Presurgery.
local pre = abductor_curves()
write("chiari_pre.csv", pre)
plot("pre")
local pre0 = at(pre, 0)

local summary = {
  landmarks = {hip_centre = HIP_CENTRE, cut_point = CUT_POINT, sacroiliac_joint = SACROILIAC},
  abduction_deg = ABDUCTION,
  muscles = ABDUCTORS,
  moment = "active moment, abduction positive (N m)",
}

-- The example technique.
local edits = osteotomy(example)
local post = abductor_curves()
write("chiari_post.csv", post)
plot("post")
summary.example = {technique = example, pre = {}, post = {}}
for _, angle in ipairs({0, 20, 40}) do
  local key = string.format("abduction_%d", angle)
  summary.example.pre[key] = at(pre, angle)
  summary.example.post[key] = at(post, angle)
end
summary.procedure = m:procedure()
for _ = 1, edits do m:undo() end

-- Figure 6.5: one parameter varied, the other two at the example's values.
local function family(parameter, values, file)
  local f = {x = pre.x, y = pre.y, curves = {}}
  for _, v in ipairs(values) do
    local t = {ang = example.ang, dis = example.dis, rot = example.rot}
    t[parameter] = v
    local n = osteotomy(t)
    local label = parameter == "dis" and string.format("dis_%gmm", v * 1000)
        or string.format("%s_%gdeg", parameter, v)
    f.curves[label] = abductor_curves().y
    for _ = 1, n do m:undo() end
  end
  rs.write_csv("" .. file, f)
end
family("ang", GRID.ang, "chiari_family_angulation.csv")
family("dis", GRID.dis, "chiari_family_displacement.csv")
family("rot", GRID.rot, "chiari_family_rotation.csv")

-- The whole grid, at the anatomical position.
summary.sweep = {}
for _, ang in ipairs(GRID.ang) do
  for _, dis in ipairs(GRID.dis) do
    for _, rot in ipairs(GRID.rot) do
      local n = osteotomy{ang = ang, dis = dis, rot = rot}
      local p0 = at(abductor_curves(), 0)
      for _ = 1, n do m:undo() end
      summary.sweep[#summary.sweep + 1] = {
        ang = ang, dis = dis, rot = rot, abductors = p0.abductors,
        gluteus_medius = p0.gluteus_medius,
        abductors_change_percent = percent(p0.abductors, pre0.abductors),
        gluteus_medius_change_percent = percent(p0.gluteus_medius, pre0.gluteus_medius)}
    end
  end
end
summary.pre_anatomical = pre0
rs.write_json("chiari_osteotomy.json", summary)
