#pragma once
// Which file a YAML node was written in. A scene composed over `base:` files holds the
// nodes of several files in one tree, and a node's position (yaml-cpp's Mark) is a line
// of its own file without the file's name: without this, an error about a value the
// base gave named the scene's file at the base's line, and a key the scene added to a
// section of its base (the merge makes the entry) named `--set`. The files are
// remembered with their nodes for as long as a holder of the returned handle lives
// (SceneFile keeps them), and locate() (parameters.hpp) asks here first.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>

namespace pendular {

struct NodeOrigin {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown
};

using RememberedNodes = std::shared_ptr<const void>;

// Every key and value below `root` (not the root itself) as written in `file`.
RememberedNodes remember_nodes_of_file(const YAML::Node& root, const std::string& file);

// A copy the program made of a value written at `origin` (YAML::Clone gives every node
// of a copy the position 1:1): the copy and every node in it remembered at `origin`.
RememberedNodes remember_copy(const YAML::Node& copy, const NodeOrigin& origin);

// A node the program made in place of one the user wrote (a relative path rewritten):
// remembered at `origin`.
RememberedNodes remember_made_node(const YAML::Node& made, const NodeOrigin& origin);

// The file and line `node` was written at, if it is a remembered node whose data is
// still the data it was remembered with (a merge that replaced a base's value by the
// scene's leaves the base's entry behind: the scene's own entry answers).
std::optional<NodeOrigin> remembered_origin(const YAML::Node& node);

}  // namespace pendular
