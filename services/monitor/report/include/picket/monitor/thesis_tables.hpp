// the thesis's published results (its 4.2-4.3, Tables 1-4), transcribed as printed, for the report
#pragma once

#include <array>
#include <string>
#include <vector>

namespace picket::monitor {

// Table 1: the sample times (s) of every robot's row
inline constexpr std::array<double, 12> kThesisTable1Times_s = {3, 5, 8, 12, 15, 19, 22, 26, 29, 33, 36, 40};

// Table 1, one robot: distances from its left and right obstacles as its sonars read them (m)
struct ThesisCentringRow {
  int robot{0};
  std::array<double, 12> left_m{};       // "Distance from left side obstacle"
  std::array<double, 12> right_m{};      // "Distance from right side obstacle"
  std::array<double, 12> total_m{};      // "Total distance between obstacles" (as printed)
  std::array<double, 12> suggested_m{};  // "Suggested position ... by arithmetic mean" (as printed)
};

// Table 1 (robots 1-4).
const std::array<ThesisCentringRow, 4>& thesis_table1();

// Tables 2-3, one robot: its measured distances to both intruders and whom the text says it follows
struct ThesisChoiceRow {
  std::string label;    // the row label as printed
  double blue_m{0.0};   // distance from blue intruder
  double green_m{0.0};  // distance from green intruder
  std::string follows;  // the intruder the thesis's text says it follows
};

// Table 2 (the layout of its Fig. 27): robot 1 follows blue, robots 2-4 green.
const std::vector<ThesisChoiceRow>& thesis_table2();
// Table 3 (its Fig. 28): robots 1-2 follow green, 3-4 blue (row 4 is printed as "Robot 3").
const std::vector<ThesisChoiceRow>& thesis_table3();

// Table 4, one sample: green intruder moving, robots 3 and 4 following it
struct ThesisFollowRow {
  double t_s{0.0};       // time
  double moved_m{0.0};   // distance moved by the intruder
  double robot3_m{0.0};  // distance intruder - robot 3
  double robot4_m{0.0};  // distance intruder - robot 4
};

// Table 4.
const std::vector<ThesisFollowRow>& thesis_table4();

}  // namespace picket::monitor
