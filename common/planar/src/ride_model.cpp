#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/layout/install_layout.hpp>
#include <crashsweep/planar/ride_model.hpp>

namespace crashsweep::planar {
namespace {

using datafile::TomlFields;

// how far a joint may be from closed in the file's initial coordinates
constexpr double kClosure_m = 1e-3;

const toml::array& tables(const TomlFields& fields, const toml::table& document, const char* key) {
  const toml::node* node = document.get(key);
  if (node == nullptr || node->as_array() == nullptr || node->as_array()->empty())
    fields.fail(document, "", key, "expected an array of tables");
  return *node->as_array();
}

double positive(const TomlFields& fields, const toml::table& table, const char* key,
                const std::string& context) {
  const double value = fields.number(table, key, context);
  if (!(value > 0.0)) fields.fail(*table.get(key), context, key, "must be positive");
  return value;
}

double non_negative(const TomlFields& fields, const toml::table& table, const char* key,
                    const std::string& context) {
  const double value = fields.number(table, key, context);
  if (value < 0.0) fields.fail(*table.get(key), context, key, "must not be negative");
  return value;
}

Eigen::Vector2d world_point(const PlanarBody& body, const Eigen::Vector2d& local) {
  const double c = std::cos(body.initial_q.z());
  const double s = std::sin(body.initial_q.z());
  return body.initial_q.head<2>() +
         Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

}  // namespace

RideModel RideModel::load(const std::filesystem::path& path) {
  const TomlFields fields(path);
  const toml::table document = fields.parse();
  fields.only(document, {"baumgarte_alpha", "baumgarte_beta", "body", "joint", "tyre"}, "");
  RideModel model;
  model.baumgarte_alpha = positive(fields, document, "baumgarte_alpha", "");
  model.baumgarte_beta = positive(fields, document, "baumgarte_beta", "");

  for (const toml::node& node : tables(fields, document, "body")) {
    const toml::table& entry = *node.as_table();
    PlanarBody body;
    body.name = fields.text(entry, "name", "body");
    const std::string context = "body " + body.name;
    fields.only(entry, {"name", "mass_kg", "inertia_kgm2", "position_m", "angle_rad"}, context);
    body.mass_kg = positive(fields, entry, "mass_kg", context);
    body.inertia_kgm2 = positive(fields, entry, "inertia_kgm2", context);
    const auto at = fields.numbers<2>(entry, "position_m", context);
    body.initial_q = Eigen::Vector3d(at[0], at[1], fields.number(entry, "angle_rad", context));
    for (const auto& other : model.bodies) {
      if (other.name == body.name) fields.fail(entry, context, "name", "given twice");
    }
    model.bodies.push_back(body);
  }

  const auto body_named = [&](const toml::table& entry, const char* key,
                              const std::string& context) {
    const std::string name = fields.text(entry, key, context);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      if (model.bodies[b].name == name) return b;
    }
    fields.fail(*entry.get(key), context, key, "no body '" + name + "'");
  };

  for (const toml::node& node : tables(fields, document, "joint")) {
    const toml::table& entry = *node.as_table();
    PlanarJoint joint;
    joint.name = fields.text(entry, "name", "joint");
    const std::string context = "joint " + joint.name;
    const std::string type = fields.text(entry, "type", context);
    const bool revolute = type == "revolute";
    if (!revolute && type != "prismatic")
      fields.fail(*entry.get("type"), context, "type", "expected revolute or prismatic");
    joint.type = revolute ? PlanarJoint::Type::kRevolute : PlanarJoint::Type::kPrismatic;
    const char* stiffness_key = revolute ? "stiffness_nm_per_rad" : "stiffness_n_per_m";
    const char* damping_key = revolute ? "damping_nms_per_rad" : "damping_ns_per_m";
    fields.only(entry,
                {"name", "type", "i", "j", "point_i_m", "point_j_m", stiffness_key, damping_key},
                context);
    joint.i = body_named(entry, "i", context);
    joint.j = body_named(entry, "j", context);
    if (joint.i == joint.j) fields.fail(*entry.get("j"), context, "j", "is body i");
    const auto ui = fields.numbers<2>(entry, "point_i_m", context);
    const auto uj = fields.numbers<2>(entry, "point_j_m", context);
    joint.point_i_m = Eigen::Vector2d(ui[0], ui[1]);
    joint.point_j_m = Eigen::Vector2d(uj[0], uj[1]);
    joint.stiffness = non_negative(fields, entry, stiffness_key, context);
    joint.damping = non_negative(fields, entry, damping_key, context);

    // the joint must close in the initial coordinates (a typo in a table shows here)
    const PlanarBody& bi = model.bodies[joint.i];
    const Eigen::Vector2d gap =
        world_point(model.bodies[joint.j], joint.point_j_m) - world_point(bi, joint.point_i_m);
    const Eigen::Vector2d axis(std::cos(bi.initial_q.z()), std::sin(bi.initial_q.z()));
    const double miss = revolute ? gap.norm() : std::abs(gap.x() * axis.y() - gap.y() * axis.x());
    if (miss > kClosure_m) {
      fields.fail(*entry.get("point_j_m"), context, "point_j_m",
                  fmt::format("the joint is open by {:.1f} mm in the bodies' initial coordinates",
                              miss * 1e3));
    }
    model.joints.push_back(joint);
  }

  for (const toml::node& node : tables(fields, document, "tyre")) {
    const toml::table& entry = *node.as_table();
    const std::string context = "tyre";
    fields.only(entry, {"wheel", "carrier", "radius_m", "stiffness_n_per_m", "damping_ns_per_m"},
                context);
    PlanarTyre tyre;
    tyre.wheel = body_named(entry, "wheel", context);
    tyre.carrier = body_named(entry, "carrier", context);
    tyre.radius_m = positive(fields, entry, "radius_m", context);
    tyre.stiffness_n_per_m = positive(fields, entry, "stiffness_n_per_m", context);
    tyre.damping_ns_per_m = non_negative(fields, entry, "damping_ns_per_m", context);
    model.tyres.push_back(tyre);
  }
  if (model.tyres.size() != 2)
    fields.fail(document, "", "tyre", "expected two tyres, the rear one first");
  return model;
}

std::size_t RideModel::body_index(const std::string& name) const {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].name == name) return b;
  }
  throw std::out_of_range("no planar body " + name);
}

double RideModel::total_mass_kg() const {
  double total = 0.0;
  for (const auto& body : bodies) total += body.mass_kg;
  return total;
}

Eigen::VectorXd RideModel::initial_coordinates() const {
  Eigen::VectorXd q(static_cast<Eigen::Index>(3 * bodies.size()));
  for (std::size_t b = 0; b < bodies.size(); ++b)
    q.segment<3>(static_cast<Eigen::Index>(3 * b)) = bodies[b].initial_q;
  return q;
}

void RideModel::remove_damping() {
  for (auto& joint : joints) joint.damping = 0.0;
  for (auto& tyre : tyres) tyre.damping_ns_per_m = 0.0;
}

std::filesystem::path ride_data_dir() { return layout::model_data_dir() / "planar"; }

}  // namespace crashsweep::planar
