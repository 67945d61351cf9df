#include "yaml_tree.hpp"

#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/node/detail/iterator.h>
#include <yaml-cpp/node/detail/memory.h>
#include <yaml-cpp/node/detail/node.h>
#include <yaml-cpp/node/impl.h>
#include <yaml-cpp/node/iterator.h>

namespace opspace::yaml_guard {

namespace detail = YAML::detail;

TreeBuilder::TreeBuilder()
    : memory_(std::make_shared<detail::memory_holder>()), anchors_{nullptr} {}

YAML::Node TreeBuilder::root() const {
  if (!root_) return YAML::Node();
  // A Node of a detail::node and its memory: the installed headers make one only through an
  // iterator (Node's own constructor for this is private).
  std::vector<detail::node*> one{root_};
  const detail::iterator_base<detail::iterator_value> it(detail::node_iterator(one.begin()),
                                                         memory_);
  return YAML::Node(*it);
}

void TreeBuilder::OnNull(const YAML::Mark& m, YAML::anchor_t a) {
  push(m, a).set_null();
  pop();
}

void TreeBuilder::OnAlias(const YAML::Mark& m, YAML::anchor_t a) {
  // The parser refuses an alias to an unknown anchor before this event: kept as a check.
  detail::node* target = a < anchors_.size() ? anchors_[a] : nullptr;
  if (!target) throw YAML::ParserException(m, "unknown anchor");
  push(*target);
  pop();
}

void TreeBuilder::OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                           const std::string& value) {
  detail::node& n = push(m, a);
  n.set_scalar(value);
  n.set_tag(tag);
  pop();
}

void TreeBuilder::OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                                  YAML::EmitterStyle::value style) {
  detail::node& n = push(m, a);
  n.set_tag(tag);
  n.set_type(YAML::NodeType::Sequence);
  n.set_style(style);
}

void TreeBuilder::OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                             YAML::EmitterStyle::value style) {
  detail::node& n = push(m, a);
  n.set_type(YAML::NodeType::Map);
  n.set_tag(tag);
  n.set_style(style);
  ++map_depth_;
}

void TreeBuilder::OnMapEnd() {
  --map_depth_;
  pop();
}

detail::node& TreeBuilder::push(const YAML::Mark& m, YAML::anchor_t a) {
  detail::node& n = memory_->create_node();
  n.set_mark(m);
  if (a != YAML::NullAnchor) {
    if (anchors_.size() <= a) anchors_.resize(a + 1, nullptr);
    anchors_[a] = &n;
  }
  push(n);
  return n;
}

void TreeBuilder::push(detail::node& n) {
  const bool needs_key =
      !stack_.empty() && stack_.back()->type() == YAML::NodeType::Map && keys_.size() < map_depth_;
  stack_.push_back(&n);
  if (needs_key) keys_.emplace_back(&n, false);
}

void TreeBuilder::pop() {
  detail::node& n = *stack_.back();
  stack_.pop_back();
  if (stack_.empty()) {
    root_ = &n;
    return;
  }
  detail::node& collection = *stack_.back();
  if (collection.type() == YAML::NodeType::Sequence) {
    collection.push_back(n, memory_);
  } else if (keys_.back().second) {
    collection.insert(*keys_.back().first, n, memory_);
    keys_.pop_back();
  } else {
    keys_.back().second = true;
  }
}

}  // namespace opspace::yaml_guard
