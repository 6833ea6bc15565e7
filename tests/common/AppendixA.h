// Appendix A's four muscle-tendon parameters of every muscle, transcribed
// independently of the model files, for tests of the readers and of the CLI.
#pragma once

namespace reconsim::test {

struct AppendixAParameters {
  const char* name;
  double max_force;             // N
  double optimal_fiber_length;  // m
  double tendon_slack_length;   // m
  double pennation_angle;       // degrees
};

// Appendix A, transcribed independently of the model files (ADDBREV is printed AADBREV).
inline const AppendixAParameters kAppendixA[] = {
    {"GMED1", 546, 0.0535, 0.0780, 8},    {"GMED2", 382, 0.0845, 0.0530, 0},
    {"GMED3", 435, 0.0646, 0.0530, 19},   {"GMIN1", 180, 0.0680, 0.0160, 10},
    {"GMIN2", 190, 0.0560, 0.0260, 0},    {"GMIN3", 215, 0.0380, 0.0510, 1},
    {"SEMIMEM", 1030, 0.0800, 0.3590, 15}, {"SEMITEN", 328, 0.2010, 0.2620, 5},
    {"BIFEMLH", 717, 0.1090, 0.3410, 0},  {"BIFEMSH", 402, 0.1730, 0.1000, 23},
    {"SAR", 104, 0.5790, 0.0400, 0},      {"ADDLONG", 418, 0.1380, 0.1100, 6},
    {"ADDBREV", 286, 0.1330, 0.0200, 0},  {"AMAG1", 346, 0.0870, 0.0600, 5},
    {"AMAG2", 312, 0.1210, 0.1300, 3},    {"AMAG3", 444, 0.1310, 0.2600, 5},
    {"TFL", 155, 0.0950, 0.4250, 3},      {"PECT", 177, 0.1330, 0.0010, 0},
    {"GRA", 108, 0.3520, 0.1400, 3},      {"GMAX1", 382, 0.1420, 0.1250, 5},
    {"GMAX2", 546, 0.1470, 0.1270, 0},    {"GMAX3", 368, 0.1440, 0.1450, 5},
    {"ILIACUS", 429, 0.1000, 0.0900, 7},  {"PSOAS", 371, 0.1040, 0.1300, 8},
    {"QUADFEM", 254, 0.0540, 0.0240, 0},  {"GEM", 109, 0.0240, 0.0390, 0},
    {"PERI", 296, 0.0260, 0.1150, 10},    {"RF", 779, 0.0840, 0.3460, 5},
    {"VASMED", 1294, 0.0890, 0.1260, 5},  {"VASINT", 1365, 0.0870, 0.1360, 3},
    {"VASLAT", 1871, 0.0840, 0.1570, 5},  {"MEDGAS", 1113, 0.0450, 0.4080, 17},
    {"LATGAS", 488, 0.0640, 0.3850, 8},   {"SOL", 2839, 0.0300, 0.2680, 25},
    {"SOLSTIF", 2839, 0.0300, 0.2680, 25}, {"TIBPOST", 1270, 0.0310, 0.3100, 12},
    {"FLEXDIG", 310, 0.0340, 0.4000, 7},  {"FLEXHAL", 322, 0.0430, 0.3800, 10},
    {"TIBANT", 603, 0.0980, 0.2230, 5},   {"PERBREV", 348, 0.0500, 0.1610, 5},
    {"PERLONG", 754, 0.0490, 0.3450, 10}, {"PERTERT", 90, 0.0790, 0.1000, 13},
    {"EXTDIG", 341, 0.1020, 0.3450, 8},   {"EXTHAL", 108, 0.1110, 0.3050, 6},
};

}  // namespace reconsim::test
