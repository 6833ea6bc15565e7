-- Achilles tendon lengthening with anterior transfer of the tibialis posterior,
-- a correction of equinovarus deformity: the example surgery of section 4.7 of
-- Delp 1990 (Figure 4.23: Achilles lengthened 1 cm, tibialis posterior transferred
-- to the base of the third metatarsal).
--
-- Edits: SOL, MEDGAS and LATGAS tendons +1 cm; TIBPOST detached from the navicular
-- and rerouted to the dorsum of the foot:
--   * its calcaneal via point (point 3, under the navicular, medial) is deleted:
--     the tendon no longer runs under the foot;
--   * its tibial point behind the medial malleolus (point 2) is moved to the front
--     of the distal tibia, {0.0300, -0.3950, -0.0050} in tibia: the tendon is passed
--     through the interosseous membrane and runs anterior to the ankle, just
--     lateral of tibialis anterior's retinaculum point {0.0329, -0.3951, -0.0177};
--   * its insertion is transferred to calcn {0.1000, 0.0300, 0.0000}, the dorsal
--     base of the third metatarsal. Reasoning: TIBANT inserts at the first
--     metatarsal base {0.1166, 0.0178, -0.0305} and PERTERT at the fifth metatarsal
--     base {0.0857, 0.0228, 0.0299}; the third lies between them (x ~ 0.10, z ~ 0),
--     and the dorsum there is higher (EXTDIG runs at y ~ 0.03-0.04 over the midfoot),
--     so y = 0.030. The location is an estimate: the dissertation gives no numbers.
--   * the rerouted path is shorter, so TIBPOST's tendon is shortened by the loss of
--     muscle-tendon length at the neutral pose (ankle 0): the transfer is sutured
--     with the fibers at their pre-transfer length (without this it is slack).
-- Pose: knee extended (0), other coordinates 0; ankle -40..30 deg, step 1.
-- Dorsiflexion moment = the ankle_df group's dorsiflexing members plus TIBPOST when
-- its moment dorsiflexes (TIBPOST is not a member of ankle_df in the model).
-- Run: reconsim run scripts/tibialis_posterior_transfer.lua --out DIR
-- Writes into DIR (--out, default "out"):
--   tibpost_pre_ankle_pf.csv, tibpost_post_ankle_pf.csv   (ankle_pf group sweep)
--   tibpost_pre_ankle_df.csv, tibpost_post_ankle_df.csv   (y = dorsiflexion moment
--       as above; curves = ankle_df members and TIBPOST)
--   tibpost_pre_tibpost.csv, tibpost_post_tibpost.csv     (TIBPOST's own moment)
--   tibialis_posterior_transfer.json  (moments at ankle 0, -20 and 10 pre and post,
--       the new TIBPOST path, the procedure text)
--   tibpost_pre.png, tibpost_post.png  (medial view of the leg, TIBPOST highlighted:
--       behind the medial malleolus before, in front of the ankle after; drawn only
--       by the reconsim program built with the render layer)
--   tibpost_pre_moments.png/.pdf, tibpost_post_moments.png/.pdf  (Figure 4.23: the
--       plantarflexion (ankle_pf) and dorsiflexion (ankle_df) moments and TIBPOST's
--       own versus ankle angle, post with the pre curves dashed; render layer only;
--       docs/plots.md)
local rs = require("reconsim")

local m = rs.load_default()
local function neutral()
  m:set{hip_flexion = 0, hip_adduction = 0, hip_rotation = 0, knee_angle = 0,
        ankle_angle = 0, subtalar_angle = 0, mtp_angle = 0}
end

local df_members = m:group("ankle_df")
local df_list = {}
for _, mu in ipairs(df_members) do df_list[#df_list + 1] = mu end
df_list[#df_list + 1] = "TIBPOST"

local function curves(tag)
  neutral()
  local sweep = {coord = "ankle_angle", from = -40, to = 30, step = 1}
  local pf = m:sweep{coord = sweep.coord, from = sweep.from, to = sweep.to, step = sweep.step,
                     group = "ankle_pf"}
  local df = m:sweep{coord = sweep.coord, from = sweep.from, to = sweep.to, step = sweep.step,
                     muscles = df_list}
  -- y: only members that dorsiflex count
  for i = 1, #df.x do
    local s = 0
    for _, mu in ipairs(df_list) do
      local v = df.curves[mu][i]
      if v > 0 then s = s + v end
    end
    df.y[i] = s
  end
  local tp = m:sweep{coord = sweep.coord, from = sweep.from, to = sweep.to, step = sweep.step,
                     muscles = {"TIBPOST"}}
  rs.write_csv("tibpost_" .. tag .. "_ankle_pf.csv", pf)
  rs.write_csv("tibpost_" .. tag .. "_ankle_df.csv", df)
  rs.write_csv("tibpost_" .. tag .. "_tibpost.csv", tp)
  local at = {}
  for i = 1, #pf.x do
    if pf.x[i] == 0 or pf.x[i] == -20 or pf.x[i] == 10 then
      at[string.format("ankle_%d", pf.x[i])] = {
        plantarflexion = pf.y[i], dorsiflexion = df.y[i], tibpost = tp.y[i]}
    end
  end
  return at
end

-- A picture of the foot and ankle from the medial side, the tendon highlighted.
local function picture(tag)
  if not rs.render then return end  -- a build without the render layer
  neutral()
  rs.render{model = m, file = "tibpost_" .. tag .. ".png", view = "medial",
            width = 1200, height = 900, highlight = {"TIBPOST"}}
end

-- Figure 4.23's display: the pre- and post-operative moments versus ankle angle.
local pre_plot
local function plot(tag)
  if not rs.plot then return end  -- a build without the render layer
  neutral()
  local p = rs.plot{model = m, coord = "ankle_angle", from = -40, to = 30, points = 71,
                    groups = {"ankle_pf", "ankle_df"}, muscles = {"TIBPOST"},
                    width = 900, height = 600,
                    title = "ankle moments, " .. tag .. "-operative",
                    compare = pre_plot, compare_label = pre_plot and "pre" or nil,
                    files = {"tibpost_" .. tag .. "_moments.png",
                             "tibpost_" .. tag .. "_moments.pdf"}}
  pre_plot = pre_plot or p
end

local summary = {pre = curves("pre")}
picture("pre")
plot("pre")
for _, mu in ipairs({"SOL", "MEDGAS", "LATGAS"}) do m:lengthen_tendon(mu, 0.01) end
neutral()
local length_pre = m:muscle("TIBPOST"):length()
m:delete_point("TIBPOST", 3)
m:move_point("TIBPOST", 2, {0.0300, -0.3950, -0.0050})
m:transfer("TIBPOST", {segment = "calcn", point = {0.1000, 0.0300, 0.0000}})
-- The rerouted path is shorter: the surgeon sutures the tendon under tension. The
-- tendon is shortened by the loss of muscle-tendon length at the neutral pose, so
-- that the fibers work at the pre-transfer length there.
neutral()
local shortening = length_pre - m:muscle("TIBPOST"):length()
if shortening > 0 then m:shorten_tendon("TIBPOST", shortening) end
summary.tibpost_tendon_shortening_m = shortening
summary.post = curves("post")
picture("post")
plot("post")
summary.tibpost_path = {
  {segment = "tibia", point = {-0.0094, -0.1348, 0.0019}},
  {segment = "tibia", point = {0.0300, -0.3950, -0.0050}},
  {segment = "calcn", point = {0.1000, 0.0300, 0.0000}},
}
summary.procedure = m:procedure()
rs.write_json("tibialis_posterior_transfer.json", summary)

-- What the terminal shows: the moments before and after at three ankle angles, and
-- where the files are.
print("Tibialis posterior transfer with Achilles lengthening (Delp 1990, 4.7)")
print(string.format("  %-12s %-16s %10s %10s", "ankle (deg)", "moment (N m)", "before", "after"))
for _, angle in ipairs({-20, 0, 10}) do
  local key = string.format("ankle_%d", angle)
  for _, what in ipairs({"plantarflexion", "dorsiflexion", "tibpost"}) do
    print(string.format("  %-12d %-16s %10.2f %10.2f", angle, what,
                        summary.pre[key][what], summary.post[key][what]))
  end
end
print("Files written to " .. rs.output_folder())
