#include "picket/monitor/thesis_tables.hpp"

namespace picket::monitor {

// transcribed from the thesis (seed/000_61d092ada2734ec2.txt, 4.2 Table 1), digits as printed
const std::array<ThesisCentringRow, 4>& thesis_table1() {
  static const std::array<ThesisCentringRow, 4> table = {{
      {1,
       {1.59, 1.56, 1.5, 1.62, 1.66, 1.59, 1.55, 1.51, 1.59, 1.43, 1.54, 1.49},
       {1.67, 1.37, 1.51, 2.53, 2.38, 2.41, 2.13, 1.81, 1.6, 1.53, 1.49, 1.44},
       {3.26, 2.93, 3.01, 4.15, 4.04, 4, 3.68, 3.33, 3.19, 2.96, 3.03, 2.93},
       {1.63, 1.47, 1.51, 2.08, 2.02, 2, 1.84, 1.66, 1.59, 1.48, 1.51, 1.46}},
      {2,
       {1.79, 1.47, 0.43, 0.81, 0.96, 0.84, 0.64, 0.7, 0.76, 0.94, 0.73, 0.78},
       {1.01, 1.12, 1.41, 1.13, 0.65, 0.31, 0.66, 0.57, 0.62, 0.83, 0.86, 0.79},
       {2.79, 2.6, 1.85, 1.94, 1.61, 1.16, 1.3, 1.26, 1.38, 1.78, 1.59, 1.57},
       {1.4, 1.3, 0.92, 0.97, 0.81, 0.58, 0.65, 0.63, 0.69, 0.89, 0.8, 0.79}},
      {3,
       {1.28, 1.19, 1.23, 0.64, 0.91, 0.71, 0.91, 0.98, 2.86, 2.13, 2.86, 2.86},
       {1.23, 1.13, 1.22, 1.04, 0.81, 0.86, 0.83, 1.06, 2.69, 2.36, 2.23, 2.23},
       {2.51, 2.32, 2.45, 1.68, 1.72, 1.57, 1.74, 2.04, 5.55, 4.48, 5.09, 5.09},
       {1.25, 1.22, 1.23, 0.84, 0.86, 0.79, 0.87, 1.02, 2.77, 2.24, 2.54, 2.54}},
      {4,
       {0.94, 0.83, 0.7, 1.53, 1.07, 1.17, 0.92, 1.17, 3.04, 0.97, 0.83, 0.6},
       {1.05, 1.28, 1.21, 1.48, 1.47, 1, 1.14, 1.05, 1.07, 1.04, 1.27, 1.49},
       {1.99, 2.1, 1.91, 3.01, 2.54, 2.16, 2.06, 2.22, 4.12, 2.01, 2.09, 2.09},
       {1, 0.98, 0.96, 1.51, 1.27, 1.08, 1.03, 1.11, 2.06, 1.01, 1.05, 1.05}},
  }};
  return table;
}

// 4.3 Table 2; who follows whom from the text under it
const std::vector<ThesisChoiceRow>& thesis_table2() {
  static const std::vector<ThesisChoiceRow> table = {
      {"Robot 1", 6.05, 6.55, "blue"},
      {"Robot 2", 6.06, 5.37, "green"},
      {"Robot 3", 6.28, 5.27, "green"},
      {"Robot 4", 8.52, 5.51, "green"},
  };
  return table;
}

// 4.3 Table 3; the fourth row is labelled "Robot 3" in the thesis
const std::vector<ThesisChoiceRow>& thesis_table3() {
  static const std::vector<ThesisChoiceRow> table = {
      {"Robot 1", 6.35, 5.05, "green"},
      {"Robot 2", 5.09, 5.05, "green"},
      {"Robot 3", 4.99, 5.44, "blue"},
      {"Robot 3 (sic; robot 4)", 7.29, 5.25, "blue"},
  };
  return table;
}

// 4.3 Table 4
const std::vector<ThesisFollowRow>& thesis_table4() {
  static const std::vector<ThesisFollowRow> table = {
      {1, 0, 1.8, 1.82},
      {5, 0.65, 1.83, 1.84},
      {9, 1.05, 1.8, 1.79},
      {13, 1.45, 1.81, 1.8},
  };
  return table;
}

}  // namespace picket::monitor
