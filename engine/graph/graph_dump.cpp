// RenderGraph::dump() and dumpGraphviz(): the compiled graph for people.
#include <algorithm>
#include <sstream>

#include "engine/graph/history.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::graph {
namespace {

std::string dotQuote(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"') ? std::string("\\\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string RenderGraph::dump() const {
  std::ostringstream out;
  if (!compiledOk_) return "render graph: not compiled\n";
  out << "render graph " << id_ << ": output " << outputSize_.x << "x" << outputSize_.y << ", "
      << passes_.size() << " passes (" << compiled_.order.size() << " run, "
      << compiled_.culled.size() << " culled), " << compiled_.transients.size()
      << " transient textures in " << compiled_.slots.size() << " physical";
  if (!compiled_.bufferTransients.empty())
    out << ", " << compiled_.bufferTransients.size() << " transient buffers in "
        << compiled_.bufferSlots.size() << " physical";
  out << "\n";
  out << "passes, in order:\n";
  int position = 0;
  for (std::uint32_t p : compiled_.order) {
    const Pass& pass = passes_[p];
    out << "  " << position++ << ". " << pass.name << " (" << passKindName(pass.kind) << ")";
    if (pass.sideEffect) out << " [side effect]";
    if (pass.keep) out << " [keep]";
    out << "\n";
    for (const Texture& t : pass.reads)
      out << "       reads  " << versionName(t.resource_, t.version_) << "\n";
    for (const Texture& t : pass.writes) {
      out << "       writes " << versionName(t.resource_, t.version_);
      if (isOutputVersion(resources_[t.resource_], t.version_)) out << " (output)";
      out << "\n";
    }
  }
  if (!compiled_.culled.empty()) {
    out << "culled:\n";
    for (const auto& culled : compiled_.culled)
      out << "  " << culled.name << ": " << culled.reason << "\n";
  }
  out << "physical textures:\n";
  for (size_t s = 0; s < compiled_.slots.size(); ++s) {
    out << "  #" << s << " " << compiled_.slots[s].describe() << ":";
    int users = 0;
    for (const auto& t : compiled_.transients)
      if (t.slot == static_cast<int>(s)) {
        out << (users++ ? ", " : " ") << "'" << t.name << "' (passes " << t.firstUse << "-"
            << (t.lastUse >= static_cast<int>(compiled_.order.size()) ? std::string("end")
                                                                      : std::to_string(t.lastUse))
            << ")";
      }
    if (users > 1) out << "  <- shared";
    out << "\n";
  }
  for (const auto& resource : resources_)
    if (resource.imported && !resource.isBuffer) out << "  imported '" << resource.name << "'\n";
  for (const auto& use : histories_)
    out << "  history '" << use.history->name() << "': " << use.history->layers().size()
        << " layers, two slots; written by "
        << (use.writer >= 0 ? "'" + passes_[static_cast<size_t>(use.writer)].name + "'"
                            : std::string("no pass"))
        << "\n";
  if (!compiled_.bufferSlots.empty() ||
      std::any_of(resources_.begin(), resources_.end(),
                  [](const Resource& r) { return r.isBuffer && r.imported; })) {
    out << "physical buffers:\n";
    for (size_t s = 0; s < compiled_.bufferSlots.size(); ++s) {
      out << "  #" << s << " " << compiled_.bufferSlots[s].describe() << ":";
      int users = 0;
      for (const auto& b : compiled_.bufferTransients)
        if (b.slot == static_cast<int>(s)) {
          out << (users++ ? ", " : " ") << "'" << b.name << "' (passes " << b.firstUse << "-"
              << (b.lastUse >= static_cast<int>(compiled_.order.size()) ? std::string("end")
                                                                        : std::to_string(b.lastUse))
              << ")";
        }
      if (users > 1) out << "  <- shared";
      out << "\n";
    }
    for (const auto& resource : resources_)
      if (resource.imported && resource.isBuffer)
        out << "  imported '" << resource.name << "' (" << resource.bufferDesc.describe() << ")\n";
  }
  return out.str();
}

std::string RenderGraph::dumpGraphviz() const {
  std::ostringstream out;
  out << "digraph render_graph {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";
  std::vector<bool> live(passes_.size(), false);
  for (std::uint32_t p : compiled_.order) live[p] = true;
  for (size_t p = 0; p < passes_.size(); ++p) {
    out << "  pass" << p << " [shape=box, label=" << dotQuote(passes_[p].name)
        << (live[p] ? ", style=filled, fillcolor=\"#cfe8ff\""
                    : ", style=dashed, color=gray, fontcolor=gray")
        << "];\n";
  }
  for (size_t r = 0; r < resources_.size(); ++r) {
    const Resource& resource = resources_[r];
    int slot = -1;
    if (resource.isBuffer) {
      for (const auto& b : compiled_.bufferTransients)
        if (b.name == resource.name) slot = b.slot;
    } else {
      for (const auto& t : compiled_.transients)
        if (t.name == resource.name) slot = t.slot;
    }
    for (size_t v = 0; v < resource.versions.size(); ++v) {
      if (v == 0 && !resource.imported && !resource.uploaded && !resource.historyPrevious) continue;
      std::string label = resource.name + " v" + std::to_string(v);
      // Buffers and textures are numbered apart, as in dump().
      if (slot >= 0) label += (resource.isBuffer ? "\\nbuffer #" : "\\n#") + std::to_string(slot);
      // Buffers are drawn as cylinders, textures as ellipses.
      out << "  res" << r << "_" << v << " [shape=" << (resource.isBuffer ? "cylinder" : "ellipse")
          << ", label=" << dotQuote(label)
          << (resource.imported       ? ", style=filled, fillcolor=\"#ffe9b3\""
              : resource.history >= 0 ? ", style=filled, fillcolor=\"#e0d4ff\""
                                      : "")
          << "];\n";
      const Version& version = resource.versions[v];
      if (version.writer >= 0)
        out << "  pass" << version.writer << " -> res" << r << "_" << v << ";\n";
      for (std::uint32_t reader : version.readers)
        out << "  res" << r << "_" << v << " -> pass" << reader << ";\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace fovea::graph
