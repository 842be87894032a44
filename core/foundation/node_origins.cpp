#include "pendular/node_origins.hpp"

#include <mutex>
#include <vector>

namespace pendular {
namespace {

struct Entry {
  YAML::Node node;
  YAML::Mark mark;  // the node's position when remembered: a node merged over since reports another
  NodeOrigin origin;
};

struct Group {
  std::vector<Entry> entries;
};

struct Registry {
  std::mutex mutex;
  std::vector<std::weak_ptr<const Group>> groups;  // in the order remembered
};

Registry& registry() {
  static Registry r;
  return r;
}

bool same_mark(const YAML::Mark& a, const YAML::Mark& b) {
  return a.pos == b.pos && a.line == b.line && a.column == b.column;
}

// Every key and value below `n`, at its own line of `file`, or all at `fixed` if given.
void collect(const YAML::Node& n, const std::string& file, const std::optional<NodeOrigin>& fixed, std::vector<Entry>& out) {
  auto add = [&](const YAML::Node& x) {
    if (x.IsDefined() && !x.Mark().is_null())
      out.push_back({x, x.Mark(), fixed ? *fixed : NodeOrigin{file, x.Mark().line + 1}});
  };
  if (n.IsMap()) {
    for (const auto& kv : n) {
      add(kv.first);
      add(kv.second);
      collect(kv.second, file, fixed, out);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) {
      add(e);
      collect(e, file, fixed, out);
    }
  }
}

RememberedNodes keep(std::shared_ptr<Group> g) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  // Forget the groups whose scenes are gone (a study composes hundreds of cases).
  std::erase_if(r.groups, [](const std::weak_ptr<const Group>& w) { return w.expired(); });
  r.groups.push_back(g);
  return g;
}

}  // namespace

RememberedNodes remember_nodes_of_file(const YAML::Node& root, const std::string& file) {
  auto g = std::make_shared<Group>();
  collect(root, file, std::nullopt, g->entries);
  return keep(std::move(g));
}

RememberedNodes remember_copy(const YAML::Node& copy, const NodeOrigin& origin) {
  auto g = std::make_shared<Group>();
  if (copy.IsDefined()) g->entries.push_back({copy, copy.Mark(), origin});
  collect(copy, origin.file, origin, g->entries);
  return keep(std::move(g));
}

RememberedNodes remember_made_node(const YAML::Node& made, const NodeOrigin& origin) {
  auto g = std::make_shared<Group>();
  g->entries.push_back({made, made.Mark(), origin});
  return keep(std::move(g));
}

std::optional<NodeOrigin> remembered_origin(const YAML::Node& node) {
  if (!node.IsDefined()) return std::nullopt;
  const YAML::Mark mark = node.Mark();
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& w : r.groups) {
    const std::shared_ptr<const Group> g = w.lock();
    if (!g) continue;
    for (const Entry& e : g->entries)
      if (e.node.is(node) && same_mark(e.mark, mark)) return e.origin;
  }
  return std::nullopt;
}

}  // namespace pendular
