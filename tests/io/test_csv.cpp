// CSV fields (io/Csv.h), the one quoting of every CSV ReconSim writes.
#include <gtest/gtest.h>

#include "reconsim/io/Csv.h"

namespace reconsim {
namespace {

TEST(Csv, PlainNamesStayAsTheyAre) {
  EXPECT_EQ(csv_field("SOLEUS"), "SOLEUS");
  EXPECT_EQ(csv_field("knee angle (deg)"), "knee angle (deg)");
  EXPECT_EQ(csv_field(""), "");
}

TEST(Csv, CommasQuotesAndLineBreaksAreQuotedAsRfc4180Says) {
  EXPECT_EQ(csv_field("GMAX,1"), "\"GMAX,1\"");
  EXPECT_EQ(csv_field("the \"long\" head"), "\"the \"\"long\"\" head\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(csv_row({"x", "a,b", "say \"hi\""}), "x,\"a,b\",\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_row({}), "");
}

}  // namespace
}  // namespace reconsim
