// Plot files drawn headless (render/PlotFiles.h): the PNG has the size asked for,
// the SVG is well-formed XML with the axis labels and one polyline per curve, the
// PDF has a sound header, cross-reference table and trailer (and pdftotext, when
// installed, finds the labels), the CSV is plot_csv's text, a failed write leaves
// an existing file as it was, and the chart reuses its plots for a same-shaped update.
#include <gtest/gtest.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkPen.h>
#include <vtkPlot.h>

#include <QFile>
#include <QXmlStreamReader>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "common/ShippedModel.h"
#include "reconsim/model/Units.h"
#include "reconsim/plot/PlotData.h"
#include "reconsim/render/PlotChart.h"
#include "reconsim/render/PlotFiles.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

// The ankle plantarflexors' tendon force before and after a 1 cm soleus
// lengthening: two live curves, two snapshots.
PlotData ankle_plot() {
  Model model = test::lower_limb();
  PlotSpec spec;
  spec.quantity = Quantity::TendonForce;
  spec.coordinate = "ankle_angle";
  spec.from = degrees_to_radians(-30);
  spec.to = degrees_to_radians(20);
  spec.points = 60;
  spec.muscles = {"SOL", "MEDGAS"};
  Plot plot(spec);
  plot.update(model, State(model));
  plot.snapshot("pre");
  const int sol = model.find_muscle("SOL");
  model.muscles[sol].parameter(MuscleParameter::TendonSlackLength) =
      model.parameter(sol, MuscleParameter::TendonSlackLength) + 0.01;
  plot.update(model, State(model));
  return plot.data();
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class PlotFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_dir("reconsim_plot_files"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

unsigned be32(const std::string& s, std::size_t at) {
  return (static_cast<unsigned char>(s[at]) << 24) | (static_cast<unsigned char>(s[at + 1]) << 16) |
         (static_cast<unsigned char>(s[at + 2]) << 8) | static_cast<unsigned char>(s[at + 3]);
}

TEST_F(PlotFiles, PngHasTheRequestedSize) {
  const fs::path png = dir_ / "ankle.png";
  render::write_plot(ankle_plot(), {png.string(), 640, 420});
  const std::string bytes = read_all(png);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(bytes, 16), 640u);
  EXPECT_EQ(be32(bytes, 20), 420u);
  // Not a blank picture: a chart of four curves compresses to more than a few bytes.
  EXPECT_GT(bytes.size(), 4000u);
}

TEST_F(PlotFiles, SvgIsWellFormedWithLabelsAndOnePolylinePerCurve) {
  const PlotData data = ankle_plot();
  const fs::path svg = dir_ / "ankle.svg";
  render::write_plot(data, {svg.string(), 800, 600});
  QFile file(QString::fromStdString(svg.string()));
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&file);
  std::string text;
  int polylines = 0;
  bool svg_root = false;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      if (xml.name() == QLatin1String("svg")) svg_root = true;
      if (xml.name() == QLatin1String("polyline")) {
        // A curve has its 60 points; axes, ticks and legend samples have few.
        const QString points = xml.attributes().value("points").toString();
        if (points.split(' ', Qt::SkipEmptyParts).size() >= 60) ++polylines;
      }
    }
    if (xml.isCharacters()) text += xml.text().toString().toStdString();
  }
  ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString() << " at line "
                               << xml.lineNumber();
  EXPECT_TRUE(svg_root);
  EXPECT_NE(text.find(data.x_label), std::string::npos) << text;
  EXPECT_NE(text.find(data.y_label), std::string::npos);
  EXPECT_NE(text.find("SOL (pre)"), std::string::npos);  // the legend
  EXPECT_EQ(polylines, static_cast<int>(data.curves.size()));
}

TEST_F(PlotFiles, PdfHasHeaderCrossReferenceAndTrailer) {
  const PlotData data = ankle_plot();
  const fs::path pdf = dir_ / "ankle.pdf";
  render::write_plot(data, {pdf.string(), 800, 600});
  const std::string bytes = read_all(pdf);
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(bytes.substr(0, 5), "%PDF-");
  // startxref points at the cross-reference table, which lists every object.
  const std::size_t startxref = bytes.rfind("startxref");
  ASSERT_NE(startxref, std::string::npos);
  const long xref_at = std::strtol(bytes.c_str() + startxref + 9, nullptr, 10);
  ASSERT_GT(xref_at, 0);
  ASSERT_LT(static_cast<std::size_t>(xref_at), bytes.size());
  EXPECT_EQ(bytes.substr(xref_at, 4), "xref");
  std::istringstream xref(bytes.substr(xref_at + 4));
  long first = -1, count = -1;
  xref >> first >> count;
  EXPECT_EQ(first, 0);
  EXPECT_GT(count, 3);
  // Each in-use entry's offset is where its object starts ("N 0 obj").
  std::string offset, generation, kind;
  for (long i = 0; i < count && xref >> offset >> generation >> kind; ++i) {
    if (kind != "n") continue;
    const std::string object =
        std::to_string(first + i) + " " + std::to_string(std::stol(generation)) + " obj";
    EXPECT_EQ(bytes.compare(std::stol(offset), object.size(), object), 0) << "object " << i;
  }
  EXPECT_NE(bytes.find("trailer", xref_at), std::string::npos);
  EXPECT_NE(bytes.find("/Root"), std::string::npos);
  EXPECT_NE(bytes.rfind("%%EOF"), std::string::npos);

  // The labels are text, not pixels.
  if (std::system("command -v pdftotext >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  }
  const fs::path txt = dir_ / "ankle.txt";
  ASSERT_EQ(std::system(("pdftotext '" + pdf.string() + "' '" + txt.string() + "'").c_str()), 0);
  const std::string text = read_all(txt);
  EXPECT_NE(text.find(data.x_label), std::string::npos) << text;
  EXPECT_NE(text.find(data.y_label), std::string::npos) << text;
  EXPECT_NE(text.find("SOL (pre)"), std::string::npos) << text;
}

TEST_F(PlotFiles, CsvIsThePlotsValuesAndSeveralFilesAreWrittenAtOnce) {
  const PlotData data = ankle_plot();
  const fs::path csv = dir_ / "ankle.csv";
  const fs::path png = dir_ / "ankle.PNG";
  render::write_plots(data, {{csv.string(), 800, 600}, {png.string(), 320, 240}});
  EXPECT_EQ(read_all(csv), plot_csv(data));
  EXPECT_EQ(be32(read_all(png), 16), 320u);
}

TEST_F(PlotFiles, BadOptionsAreRefusedAndAFailureKeepsTheOldFile) {
  const PlotData data = ankle_plot();
  EXPECT_THROW(render::write_plot(data, {(dir_ / "a.jpg").string(), 800, 600}),
               std::invalid_argument);
  EXPECT_THROW(render::write_plot(data, {(dir_ / "a.png").string(), 8, 600}),
               std::invalid_argument);
  EXPECT_THROW(render::write_plot(PlotData{}, {(dir_ / "a.png").string(), 800, 600}),
               std::invalid_argument);
  EXPECT_THROW(render::write_plot(data, {(dir_ / "missing" / "a.svg").string(), 800, 600}),
               std::runtime_error);
  // An existing file is kept when the new plot cannot be drawn (curves of unequal
  // lengths), and no temporary file is left.
  const fs::path old = dir_ / "old.pdf";
  std::ofstream(old) << "previous";
  PlotData broken = data;
  broken.curves[0].y.pop_back();
  EXPECT_THROW(render::write_plot(broken, {old.string(), 800, 600}), std::invalid_argument);
  EXPECT_EQ(read_all(old), "previous");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(PlotChart, ReusesItsPlotsForTheSameShapeAndStylesSnapshots) {
  const PlotData data = ankle_plot();
  render::PlotChart chart;
  chart.set_data(data);
  EXPECT_EQ(chart.curve_count(), 4);
  vtkPlot* first = chart.chart()->GetPlot(0);
  chart.set_cursor(5.0);
  EXPECT_EQ(chart.chart()->GetNumberOfPlots(), 5);  // the cursor
  PlotData moved = data;
  for (double& y : moved.curves[0].y) y *= 0.5;
  chart.set_data(moved);
  EXPECT_EQ(chart.chart()->GetPlot(0), first);  // the same plot, new values
  EXPECT_EQ(chart.chart()->GetNumberOfPlots(), 5);
  // A snapshot has its live curve's color, dashed.
  unsigned char live[3], snapshot[3];
  chart.chart()->GetPlot(0)->GetColor(live);
  chart.chart()->GetPlot(2)->GetColor(snapshot);
  EXPECT_EQ(std::string(live, live + 3), std::string(snapshot, snapshot + 3));
  EXPECT_EQ(chart.chart()->GetPlot(2)->GetLabel(), "SOL (pre)");
  EXPECT_EQ(chart.chart()->GetPlot(0)->GetPen()->GetLineType(), vtkPen::SOLID_LINE);
  EXPECT_NE(chart.chart()->GetPlot(2)->GetPen()->GetLineType(), vtkPen::SOLID_LINE);
  chart.set_cursor(std::nullopt);
  moved.curves.pop_back();
  chart.set_data(moved);
  EXPECT_EQ(chart.curve_count(), 3);

  // A second snapshot of SOL: the same color, another dash pattern.
  PlotCurve second = data.curves[0];
  second.label = "SOL (post 2)";
  second.snapshot = true;
  moved.curves.push_back(second);
  chart.set_data(moved);
  ASSERT_EQ(chart.curve_count(), 4);
  unsigned char again[3];
  chart.chart()->GetPlot(3)->GetColor(again);
  EXPECT_EQ(std::string(live, live + 3), std::string(again, again + 3));
  EXPECT_NE(chart.chart()->GetPlot(3)->GetPen()->GetLineType(),
            chart.chart()->GetPlot(2)->GetPen()->GetLineType());
}

TEST(PlotChart, PutsItsLegendWhereTheCurvesAreNot) {
  // A curve rising to the top right corner, where the legend goes by default.
  PlotData data;
  PlotCurve rising;
  rising.label = "rising";
  for (int i = 0; i <= 40; ++i) {
    rising.x.push_back(i);
    rising.y.push_back(i * 0.5);
  }
  data.curves = {rising};
  render::PlotChart chart;
  chart.set_data(data);
  chart.fit_legend(800, 600);
  EXPECT_EQ(chart.legend_placement().position, LegendPosition::TopLeft);
  EXPECT_EQ(chart.legend_placement().covered, 0);
  EXPECT_EQ(chart.chart()->GetLegend()->GetHorizontalAlignment(), vtkChartLegend::LEFT);
  EXPECT_EQ(chart.chart()->GetLegend()->GetVerticalAlignment(), vtkChartLegend::TOP);
  // Falling instead: the top right is free again, and the legend goes back there.
  for (double& y : data.curves[0].y) y = 20.0 - y;
  chart.set_data(data);
  EXPECT_EQ(chart.legend_placement().position, LegendPosition::TopRight);
  EXPECT_EQ(chart.chart()->GetLegend()->GetHorizontalAlignment(), vtkChartLegend::RIGHT);
}

}  // namespace
}  // namespace reconsim
