// The browser viewer's page: one self-contained HTML file that needs no network to open. It holds
// the viewer's script and style (exporters/viewer, bundled with its npm libraries at build time and
// built into the binary) and the data it shows as inline JSON: a FOON graph (a recipe, a task tree
// or the whole universe), a plan or cook script as a timeline per hand, and a trajectory of the
// two arms with the robot model and the kitchen. docs/viewer.md describes the page.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "src/model/universe.h"

namespace foonkb {

// Error(NotBuilt) unless this build has the viewer's script (its npm packages were installed when it
// was configured).
void require_viewer_built();

// What one page shows; a null part is left out.
struct ViewerData {
  std::string title;
  nlohmann::json graph;       // viewer_graph_json()
  nlohmann::json plan;        // viewer_plan_json()
  nlohmann::json trajectory;  // viewer_trajectory_json()
};

// A universe as the graph the page draws: object nodes with their states, functional units as motion
// nodes with their input and output objects. `neighbourhoods`: the page draws only the
// neighbourhood of a node the reader chooses (for the whole universe), else the whole graph.
nlohmann::json viewer_graph_json(const Universe& universe, bool neighbourhoods);

// An input document and the file it came from (named in errors).
struct ViewerInput {
  nlohmann::json document;
  std::string file;
};

// A plan or a cook script as `plan` and `cook` write them (an object with a "steps" array);
// Error(BadInput) with the JSON path otherwise.
nlohmann::json viewer_plan_json(nlohmann::json document, const std::string& file);

// A trajectory message (trajectory_msgs/JointTrajectory as `motion` writes it, ROS 2 or ROS 1 times),
// its segments (null document: none), the robot model it moves (data/robot/dual_ur3e.json's format)
// and the kitchen (an environment document; null: none). Error(BadInput) with the file and JSON path
// for a message or robot model the page cannot animate.
nlohmann::json viewer_trajectory_json(const ViewerInput& message, const ViewerInput& segments,
                                      const ViewerInput& robot, const ViewerInput& kitchen);

// Writes the page; Error(NotBuilt) as require_viewer_built().
void write_viewer_page(std::ostream& out, const ViewerData& data);

}  // namespace foonkb
