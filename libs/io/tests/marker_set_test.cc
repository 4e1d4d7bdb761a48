#include "motid/io/marker_set.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

MarkerSet Parse(const std::string& text) {
  std::istringstream in(text);
  return ReadMarkerSet(in, "mem.yaml");
}

TEST(MarkerSet, ReadsBlockAndFlowForms) {
  const MarkerSet s = Parse(
      "markers:\n"
      "  - name: RASI\n"
      "    link: pelvis\n"
      "    offset: [0.1, -0.02, 3e-2]\n"
      "    weight: 10\n"
      "    fixed: true\n"
      "  - {name: LASI, link: pelvis, offset: [0, 0, 0]}\n");
  ASSERT_EQ(s.size(), 2);
  EXPECT_EQ(s.markers[0].name, "RASI");
  EXPECT_EQ(s.markers[0].link, "pelvis");
  EXPECT_DOUBLE_EQ(s.markers[0].offset.z(), 0.03);
  EXPECT_DOUBLE_EQ(s.markers[0].weight, 10.0);
  EXPECT_TRUE(s.markers[0].fixed);
  EXPECT_DOUBLE_EQ(s.markers[1].weight, 1.0);
  EXPECT_FALSE(s.markers[1].fixed);
  EXPECT_EQ(s.Find("LASI"), 1);
  EXPECT_EQ(s.Find("nope"), -1);
}

TEST(MarkerSet, ConvertsUnitsToMetres) {
  const MarkerSet s = Parse("units: mm\nmarkers:\n  - {name: A, link: l, offset: [10, 20, -30]}\n");
  EXPECT_TRUE(s.markers[0].offset.isApprox(Vector3(0.01, 0.02, -0.03)));
  EXPECT_EQ(Parse("markers: []\n").size(), 0);
}

TEST(MarkerSet, RoundTripsExactly) {
  MarkerSet s;
  s.markers.push_back({"R.ASIS", "pelvis", Vector3(0.1, 1.0 / 3.0, -2e-5), 0.5, true});
  s.markers.push_back(
      {"needs: quoting, \"really\"", "femur r", Vector3(1e-17, 0, 12.25), 0, false});
  s.markers.push_back({"true", "123", Vector3::Zero(), 1.0, false});
  s.markers.push_back({"tab\there", "#hash", Vector3(-0.0, 5, 6), 2.0, false});
  testing::ScratchDir dir;
  WriteMarkerSet(dir / "set.yaml", s);
  const MarkerSet r = ReadMarkerSet(dir / "set.yaml");
  ASSERT_EQ(r.size(), s.size());
  for (int i = 0; i < s.size(); ++i) {
    EXPECT_EQ(r.markers[i].name, s.markers[i].name);
    EXPECT_EQ(r.markers[i].link, s.markers[i].link);
    EXPECT_EQ(r.markers[i].offset, s.markers[i].offset);
    EXPECT_EQ(r.markers[i].weight, s.markers[i].weight);
    EXPECT_EQ(r.markers[i].fixed, s.markers[i].fixed);
  }
  EXPECT_EQ(Parse(MarkerSetToYaml(MarkerSet{})).size(), 0);
}

TEST(MarkerSet, WriterRejectsInvalidSets) {
  MarkerSet s;
  s.markers.push_back({"A", "l", Vector3::Zero(), 1.0, false});
  s.markers.push_back({"A", "l", Vector3::Zero(), 1.0, false});
  EXPECT_THROW(MarkerSetToYaml(s), Error);
  s.markers.pop_back();
  s.markers[0].offset.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(MarkerSetToYaml(s), Error);
  s.markers[0].offset.x() = 0;
  s.markers[0].link = "";
  EXPECT_THROW(MarkerSetToYaml(s), Error);
}

TEST(MarkerSet, RejectsBadFilesNamingLineAndKeyPath) {
  struct Case {
    std::string what, text;
    std::vector<std::string> expected;
  };
  const std::string a = "  - {name: A, link: l, offset: [0, 0, 0]}\n";
  const std::vector<Case> cases = {
      {"empty", "", {"mem.yaml", "mapping"}},
      {"not a mapping", "- 1\n", {"mem.yaml:1:", "mapping"}},
      {"syntax", "markers: [\n  {name: A\n", {"mem.yaml:", "YAML syntax error"}},
      {"no markers", "units: m\n", {"mem.yaml:1:", "markers", "missing"}},
      {"unknown top key", "markers: []\nmarker: []\n", {"mem.yaml:2:", "marker", "unknown key"}},
      {"markers not a sequence", "markers: 3\n", {"mem.yaml:1:", "markers", "sequence"}},
      {"bad units", "units: feet\nmarkers: []\n", {"mem.yaml:1:", "units", "feet"}},
      {"unknown marker key",
       "markers:\n  - {name: A, link: l, offset: [0, 0, 0], colour: red}\n",
       {"mem.yaml:2:", "markers[0].colour", "unknown key"}},
      {"missing link",
       "markers:\n" + a + "  - {name: B, offset: [0, 0, 0]}\n",
       {"mem.yaml:3:", "markers[1].link", "missing"}},
      {"missing name",
       "markers:\n  - link: l\n    offset: [0, 0, 0]\n",
       {"mem.yaml:2:", "markers[0].name", "missing"}},
      {"missing offset",
       "markers:\n  - {name: A, link: l}\n",
       {"mem.yaml:2:", "markers[0].offset", "missing"}},
      {"short offset",
       "markers:\n  - {name: A, link: l, offset: [0, 0]}\n",
       {"mem.yaml:2:", "markers[0].offset", "3 numbers"}},
      {"bad number",
       "markers:\n  - name: A\n    link: l\n    offset: [0, 1x, 0]\n",
       {"mem.yaml:4:", "markers[0].offset[1]", "1x"}},
      {"nan",
       "markers:\n  - {name: A, link: l, offset: [.nan, 0, 0]}\n",
       {"mem.yaml:2:", "markers[0].offset[0]", "finite"}},
      {"huge",
       "markers:\n  - {name: A, link: l, offset: [1e999, 0, 0]}\n",
       {"mem.yaml:2:", "markers[0].offset[0]"}},
      {"negative weight",
       "markers:\n  - {name: A, link: l, offset: [0, 0, 0], weight: -1}\n",
       {"mem.yaml:2:", "markers[0].weight", ">= 0"}},
      {"bad bool",
       "markers:\n  - {name: A, link: l, offset: [0, 0, 0], fixed: 2}\n",
       {"mem.yaml:2:", "markers[0].fixed", "true or false"}},
      {"empty name",
       "markers:\n  - {name: '', link: l, offset: [0, 0, 0]}\n",
       {"mem.yaml:2:", "markers[0].name", "non-empty"}},
      {"name is a map",
       "markers:\n  - {name: {x: 1}, link: l, offset: [0, 0, 0]}\n",
       {"mem.yaml:2:", "markers[0].name"}},
      {"duplicate marker", "markers:\n" + a + a, {"mem.yaml:3:", "markers[1].name", "twice"}},
      {"duplicate key",
       "markers:\n  - {name: A, name: B, link: l, offset: [0, 0, 0]}\n",
       {"mem.yaml:2:", "markers[0].name", "twice"}},
      {"marker not a map", "markers:\n  - RASI\n", {"mem.yaml:2:", "markers[0]", "mapping"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse(c.text); }, c.expected));
  }
}

TEST(MarkerSet, EveryTruncationAndByteFlipEndsCleanly) {
  MarkerSet s;
  for (int i = 0; i < 3; ++i)
    s.markers.push_back(
        {std::string("M").append(std::to_string(i)), "link", Vector3(i, 0.5, -i), 1.0 + i, i == 1});
  const std::string text = MarkerSetToYaml(s) + "# end\n";
  for (std::size_t n = 0; n < text.size(); ++n)
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(text.substr(0, n)); })) << n;
  std::string flipped = text;
  for (std::size_t i = 0; i < text.size(); ++i) {
    for (char c : {'[', '{', ':', '\'', '&', '*', '\0'}) {
      flipped[i] = c;
      ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(flipped); })) << i << " " << c;
    }
    flipped[i] = text[i];
  }
}

TEST(MarkerSet, DuplicateTopLevelKeysNameTheLine) {
  const std::string m = "  - {name: A, link: l, offset: [0, 0, 0]}\n";
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse("units: mm\nmarkers:\n" + m + "units: m\n"); },
                                       {"mem.yaml:4:", "units", "twice"}));
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse("markers:\n" + m + "markers: []\n"); },
                                       {"mem.yaml:3:", "markers", "twice"}));
}

TEST(MarkerSet, MarkerMapsWithOneTargetTwiceAreRejected) {
  const std::vector<std::string> labels = {"LASI", "RASI", "SACR"};
  EXPECT_EQ(MapMarkerLabels(labels, {{"LASI", "L.ASIS", "c.yaml:3: marker_map.LASI"}}),
            (std::vector<std::string>{"L.ASIS", "RASI", "SACR"}));
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] {
        MapMarkerLabels(labels, {{"LASI", "ASIS", "c.yaml:3: marker_map.LASI"},
                                 {"RASI", "ASIS", "c.yaml:4: marker_map.RASI"}});
      },
      {"c.yaml:4: marker_map.RASI", "'RASI' and 'LASI'", "c.yaml:3", "both map to marker 'ASIS'"}));
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] {
        MapMarkerLabels(labels, {{"LASI", "SACR", "c.yaml:3: marker_map.LASI"}});
      },
      {"c.yaml:3: marker_map.LASI", "maps to 'SACR'", "also has as label 'SACR'"}));
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] {
        MapMarkerLabels(labels, {{"LASI", "X", "c.yaml:3: marker_map.LASI"},
                                 {"LASI", "Y", "c.yaml:4: marker_map.LASI"}});
      },
      {"c.yaml:4", "mapped twice", "c.yaml:3"}));
}

}  // namespace
}  // namespace motid
