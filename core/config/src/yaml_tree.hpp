// The node tree of a YAML document built from the parser's events, so that the checks of
// yaml_guard.cpp and the tree share one parse (YAML::Load would parse the text a second time).
// What yaml-cpp 0.7's own builder (src/nodebuilder.cpp, not installed) does, through the
// installed detail headers: each node keeps its Mark, a key given twice stays two pairs.
#pragma once

#include <utility>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/node/node.h>
#include <yaml-cpp/node/ptr.h>

namespace opspace::yaml_guard {

class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder();
  /// The document's root; an invalid node when there was no document.
  YAML::Node root() const;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override;
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override;
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                const std::string& value) override;
  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                       YAML::EmitterStyle::value style) override;
  void OnSequenceEnd() override { pop(); }
  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                  YAML::EmitterStyle::value style) override;
  void OnMapEnd() override;

 private:
  YAML::detail::node& push(const YAML::Mark& m, YAML::anchor_t a);
  void push(YAML::detail::node& n);
  void pop();

  YAML::detail::shared_memory_holder memory_;
  YAML::detail::node* root_ = nullptr;
  std::vector<YAML::detail::node*> stack_;
  std::vector<YAML::detail::node*> anchors_;  ///< Index = anchor (anchors start at 1).
  std::vector<std::pair<YAML::detail::node*, bool>> keys_;  ///< A map's key; its value seen.
  std::size_t map_depth_ = 0;
};

}  // namespace opspace::yaml_guard
