#include "element.h"

#include <algorithm>

namespace touchdown::sim {

void ElementBuilder::States(Section section, int position, int sub, int count,
                            std::function<void(int)> set) {
  const int order = static_cast<int>(requests_.size());
  requests_.push_back({section, position, sub, order, count, std::move(set)});
}

void ElementBuilder::StateOf(Section section, int position, int sub, std::function<void(int)> set) {
  links_.push_back({section, position, sub, std::move(set)});
}

int ElementBuilder::LayOut(int first) {
  std::vector<Request*> r;
  for (Request& q : requests_) r.push_back(&q);
  std::sort(r.begin(), r.end(), [](const Request* a, const Request* b) {
    if (a->section != b->section) return a->section < b->section;
    if (a->position != b->position) return a->position < b->position;
    if (a->sub != b->sub) return a->sub < b->sub;
    return a->order < b->order;
  });
  for (Request* q : r) {
    q->set(first);
    for (Link& l : links_)
      if (l.section == q->section && l.position == q->position && l.sub == q->sub) l.set(first);
    first += q->count;
  }
  return first;
}

void ElementBuilder::LayOutFriction(int first) {
  for (auto& set : friction_set_) set(first++);
}

}  // namespace touchdown::sim
