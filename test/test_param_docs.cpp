// Every node's README parameter table is its declarations (the *_node_params.h headers),
// rendered by vpp_ros::markdownTable. A table edited by hand, or a declaration changed
// without its table, fails here; `make param-docs` rewrites the tables from the headers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vpp_motion/motion_node_params.h"
#include "vpp_perception/perception_node_params.h"
#include "vpp_sim/sim_node_params.h"
#include "vpp_task/handeye_node_params.h"
#include "vpp_task/task_node_params.h"

namespace {

const std::string kBegin =
    "<!-- parameters: generated from the node's *_node_params.h by make param-docs -->\n";
const std::string kEnd = "<!-- end of parameters -->";

struct NodeDoc {
  std::string readme;
  std::vector<vpp_ros::ParamSpec> specs;
  std::string begin = kBegin;  // a second node of a package has its own opening line
};

std::vector<NodeDoc> nodeDocs() {
  const std::string root = VPP_REPO_ROOT;
  return {{root + "/src/vpp_sim/README.md", vpp_sim::simNodeParams()},
          {root + "/src/vpp_perception/README.md", vpp_perception::perceptionNodeParams()},
          {root + "/src/vpp_motion/README.md", vpp_motion::motionNodeParams()},
          {root + "/src/vpp_task/README.md", vpp_task::taskNodeParams()},
          {root + "/src/vpp_task/README.md", vpp_task::handeyeNodeParams(),
           "<!-- handeye_node parameters: generated from handeye_node_params.h by make param-docs -->\n"}};
}

std::string fileText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST(ParamDocs, EveryNodesReadmeTableIsItsDeclarations) {
  const bool write = std::getenv("VPP_WRITE_PARAM_DOCS") != nullptr;
  for (const auto& doc : nodeDocs()) {
    std::string text = fileText(doc.readme);
    const size_t b = text.find(doc.begin), e = text.find(kEnd, b == std::string::npos ? 0 : b);
    ASSERT_NE(b, std::string::npos) << doc.readme << " has no line " << doc.begin;
    ASSERT_NE(e, std::string::npos) << doc.readme << " has no line " << kEnd;
    ASSERT_LT(b, e) << doc.readme;
    const std::string table = vpp_ros::markdownTable(doc.specs);
    const std::string written = text.substr(b + doc.begin.size(), e - b - doc.begin.size());
    if (write && written != table) {
      text.replace(b + doc.begin.size(), e - b - doc.begin.size(), table);
      std::ofstream(doc.readme) << text;
      std::printf("rewrote the parameter table of %s\n", doc.readme.c_str());
      continue;
    }
    EXPECT_EQ(written, table) << doc.readme << ": its parameter table differs from the declarations; "
                              << "`make param-docs` rewrites it";
  }
}

TEST(ParamDocs, EveryDeclaredDefaultIsWithinItsRangeAndNamesAreUnique) {
  for (const auto& doc : nodeDocs()) {
    std::vector<std::string> names;
    for (const auto& s : doc.specs) {
      EXPECT_FALSE(s.doc.empty()) << s.name;
      for (const auto& n : names) EXPECT_NE(n, s.name) << doc.readme;
      names.push_back(s.name);
      if (s.type == vpp_ros::ParamType::kNumber || s.type == vpp_ros::ParamType::kInteger) {
        EXPECT_LE(s.min, s.number_default) << s.name;
        EXPECT_LE(s.number_default, s.max) << s.name;
        if (s.type == vpp_ros::ParamType::kInteger) {
          EXPECT_EQ(s.number_default, std::round(s.number_default)) << s.name;
        }
      }
      if (s.type == vpp_ros::ParamType::kChoice) {
        bool listed = false;
        for (const auto& c : s.choices) listed |= c == s.text_default;
        EXPECT_TRUE(listed) << s.name << " defaults to " << s.text_default << ", not one of its choices";
      }
    }
  }
}

TEST(ParamDocs, TheTableShowsTypeDefaultRangeAndUnit) {
  const std::string t =
      vpp_ros::markdownTable({vpp_ros::param::number("lift", 0.1, 0.02, 0.3, "m", "lift"),
                              vpp_ros::param::choice("corners", "subpixel", {"subpixel", "harris"}, "c"),
                              vpp_ros::param::required("urdf", "the URDF")});
  EXPECT_NE(t.find("| `~lift` | double | 0.1 | [0.02, 0.3] | m | lift |"), std::string::npos) << t;
  EXPECT_NE(t.find("| `~corners` | string | `subpixel` | `subpixel`, `harris` |  | c |"), std::string::npos)
      << t;
  EXPECT_NE(t.find("| `~urdf` | string | (required) |  |  | the URDF |"), std::string::npos) << t;
}
