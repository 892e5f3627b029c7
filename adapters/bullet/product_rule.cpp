// SPDX-License-Identifier: MIT
// Bullet's product rule (btManifoldResult.cpp:56-71): one value per object whose products give each pair's value.
#include "adapters/bullet/product_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace pba::adapters {
namespace {

/// Largest gap accepted between a pair value and the product of its objects' values, relative to max(1, value).
constexpr double kFactorTolerance = 1e-12;

enum class Role { Sphere, Particle, Static };

/// Objects no pair can tell apart (same name id and role). One value per class suffices: replacing the members'
/// values by their geometric mean keeps every product with the others and among themselves.
struct Class {
  int nameId = MaterialIndex::kUnnamed;
  Role role = Role::Sphere;
  std::size_t count = 0;
  std::size_t members[2] = {0, 0};  ///< first two object ids, named in the reason text
};

/// A class value c * t^s, with t the free scale of its component (s = +-1); s = 0 is the value 0.
struct Unknown {
  double c = 0.0;
  int s = 0;
  int component = -1;
};

class ProductSolver {
 public:
  ProductSolver(const Scene& s, const MaterialIndex& index, double Material::*q);
  bool solve(const char* what, std::string* why);
  std::vector<double> perObject() const;

 private:
  void addObject(std::size_t id, const std::string& name, Role role);
  bool touches(std::size_t i, std::size_t j) const;
  double pairValue(std::size_t i, std::size_t j) const { return index_.pair(cls_[i].nameId, cls_[j].nameId).*q_; }
  bool hasPositivePair(std::size_t i) const;
  void spanComponent(std::size_t root);
  void fixScales();
  bool verify(const char* what, std::string* why) const;

  const Scene& scene_;
  const MaterialIndex& index_;
  double Material::*q_;
  std::vector<Class> cls_;
  std::vector<std::size_t> classOf_;                   ///< per object id
  std::unordered_map<long long, std::size_t> lookup_;  ///< (name id, role) -> class
  std::vector<Unknown> x_;                             ///< per class
  std::vector<double> scale_, firstEdge_;  ///< per component: t (NaN while free), the root's first pair value
  std::vector<double> value_;              ///< per class
};

ProductSolver::ProductSolver(const Scene& s, const MaterialIndex& index, double Material::*q)
    : scene_(s), index_(index), q_(q) {
  const ObjectIds ids(s);
  classOf_.resize(ids.size());
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    addObject(i, s.bodies[i].name, isParticle(s.bodies[i]) ? Role::Particle : Role::Sphere);
  for (std::size_t id = ids.bodies; id < ids.size(); ++id) addObject(id, ObjectIds::name(s, id), Role::Static);
}

void ProductSolver::addObject(std::size_t id, const std::string& name, Role role) {
  const int nameId = index_.nameId(name);
  const long long key = (static_cast<long long>(nameId) + 1) * 3 + static_cast<long long>(role);
  const auto it = lookup_.emplace(key, cls_.size()).first;
  if (it->second == cls_.size()) cls_.push_back(Class{nameId, role, 0, {id, id}});
  Class& c = cls_[it->second];
  if (c.count == 1) c.members[1] = id;
  ++c.count;
  classOf_[id] = it->second;
}

bool ProductSolver::touches(std::size_t i, std::size_t j) const {
  const Class& a = cls_[i];
  const Class& b = cls_[j];
  if (a.role == Role::Static || b.role == Role::Static) return a.role != b.role;  // statics meet bodies only
  if (a.role == Role::Particle && b.role == Role::Particle) return false;         // points never touch
  return i != j || a.count >= 2;  // a class of spheres meets itself once it has two members
}

bool ProductSolver::hasPositivePair(std::size_t i) const {
  for (std::size_t j = 0; j < cls_.size(); ++j)
    if (touches(i, j) && pairValue(i, j) > 0.0) return true;
  return false;
}

// Breadth-first over the pairs with a positive value: v_j = q_ij / v_i, so each class is c t^(+-1) of the root's t.
void ProductSolver::spanComponent(std::size_t root) {
  const int component = static_cast<int>(scale_.size());
  scale_.push_back(std::numeric_limits<double>::quiet_NaN());
  firstEdge_.push_back(std::numeric_limits<double>::quiet_NaN());
  x_[root] = Unknown{1.0, 1, component};
  std::vector<std::size_t> queue{root};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t i = queue[head];
    for (std::size_t j = 0; j < cls_.size(); ++j) {
      if (x_[j].component >= 0 || !touches(i, j)) continue;
      const double q = pairValue(i, j);
      if (!(q > 0.0)) continue;
      x_[j] = Unknown{q / x_[i].c, -x_[i].s, component};
      if (i == root && std::isnan(firstEdge_.back())) firstEdge_.back() = q;
      queue.push_back(j);
    }
  }
}

// A positive pair of equal signs (an odd cycle, or a class meeting itself) fixes t: c_i c_j t^(2s) = q.
// A component without one keeps a free t: a static object then carries 1 (else the root and its first
// neighbour get the same value); every choice gives the same products.
void ProductSolver::fixScales() {
  for (std::size_t i = 0; i < cls_.size(); ++i) {
    for (std::size_t j = i; j < cls_.size(); ++j) {
      const Unknown& a = x_[i];
      if (a.s == 0 || a.s != x_[j].s || !std::isnan(scale_[a.component]) || !touches(i, j)) continue;
      const double ratio = pairValue(i, j) / (a.c * x_[j].c);
      if (ratio > 0.0) scale_[a.component] = a.s > 0 ? std::sqrt(ratio) : 1.0 / std::sqrt(ratio);
    }
  }
  for (std::size_t i = 0; i < cls_.size(); ++i) {
    const Unknown& a = x_[i];
    if (a.s != 0 && cls_[i].role == Role::Static && std::isnan(scale_[a.component]))
      scale_[a.component] = a.s > 0 ? 1.0 / a.c : a.c;
  }
  for (std::size_t k = 0; k < scale_.size(); ++k)
    if (std::isnan(scale_[k])) scale_[k] = std::sqrt(firstEdge_[k]);
  value_.assign(cls_.size(), 0.0);
  for (std::size_t i = 0; i < cls_.size(); ++i) {
    const Unknown& a = x_[i];
    if (a.s != 0) value_[i] = a.s > 0 ? a.c * scale_[a.component] : a.c / scale_[a.component];
  }
}

bool ProductSolver::verify(const char* what, std::string* why) const {
  for (std::size_t i = 0; i < cls_.size(); ++i) {
    for (std::size_t j = i; j < cls_.size(); ++j) {
      if (!touches(i, j)) continue;
      const double want = pairValue(i, j);
      const double got = value_[i] * value_[j];
      if (std::abs(want - got) <= kFactorTolerance * std::max(1.0, want)) continue;
      if (!why) return false;
      const std::string& a = ObjectIds::name(scene_, cls_[i].members[0]);
      const std::string& b = ObjectIds::name(scene_, cls_[j].members[i == j ? 1 : 0]);
      std::ostringstream out;
      out << "Bullet combines " << what << " as the product of one value per object (btManifoldResult.cpp:56-71), "
          << "and no such values fit every pair of this scene: with the values its other pairs allow, (" << a << ", "
          << b << ") gets " << got << " but asks " << want
          << (index_.listed(cls_[i].nameId, cls_[j].nameId) ? "" : " (no [[materials]] entry: the default)");
      *why = out.str();
      return false;
    }
  }
  return true;
}

bool ProductSolver::solve(const char* what, std::string* why) {
  x_.assign(cls_.size(), Unknown{});
  scale_.clear();
  firstEdge_.clear();
  // A class whose pairs all ask 0 carries 0; every other class must be positive (notes: ε = 0 · anything).
  for (std::size_t i = 0; i < cls_.size(); ++i)
    if (x_[i].component < 0 && hasPositivePair(i)) spanComponent(i);
  fixScales();
  return verify(what, why);
}

std::vector<double> ProductSolver::perObject() const {
  std::vector<double> out(classOf_.size());
  for (std::size_t id = 0; id < classOf_.size(); ++id) out[id] = value_[classOf_[id]];
  return out;
}

}  // namespace

bool factorAsProduct(const Scene& s, const MaterialIndex& index, double Material::*q, const char* what,
                     std::vector<double>* perObject, std::string* why) {
  ProductSolver solver(s, index, q);
  if (!solver.solve(what, why)) return false;
  if (perObject) *perObject = solver.perObject();
  return true;
}

}  // namespace pba::adapters
