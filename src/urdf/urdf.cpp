// URDF loading. urdfdom builds the model; tinyxml (which urdfdom itself uses) gives line
// numbers for XML errors and for the <joint> elements; console_bridge messages from
// urdfdom are captured so the error says why urdfdom refused the file.
#include "lc3sim/urdf/urdf.h"

#define TIXML_USE_STL
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "lc3sim/common/edit_distance.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/common/input_file.h"
#include "urdf/xacro.h"

namespace lc3sim::urdf {
namespace {

using kinematics::Geometry;
using kinematics::Inertial;
using kinematics::Joint;
using kinematics::JointType;
using kinematics::Link;
using kinematics::RobotModel;
using kinematics::Shape;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Collects urdfdom's error messages instead of printing them.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  /// Every error in the order urdfdom gave them: the first is the reason, a later one
  /// often names the element it was parsing ("Could not parse link element for Link [l2]").
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

Eigen::Isometry3d ToIsometry(const ::urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

Geometry ToGeometry(const ::urdf::Geometry& geometry) {
  Geometry out;
  switch (geometry.type) {
    case ::urdf::Geometry::BOX: {
      const auto& box = static_cast<const ::urdf::Box&>(geometry);
      out.type = Geometry::Type::kBox;
      out.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case ::urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const ::urdf::Cylinder&>(geometry);
      out.type = Geometry::Type::kCylinder;
      out.radius = cylinder.radius;
      out.length = cylinder.length;
      break;
    }
    case ::urdf::Geometry::SPHERE: {
      out.type = Geometry::Type::kSphere;
      out.radius = static_cast<const ::urdf::Sphere&>(geometry).radius;
      break;
    }
    case ::urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const ::urdf::Mesh&>(geometry);
      out.type = Geometry::Type::kMesh;
      out.mesh_uri = mesh.filename;
      out.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  return out;
}

JointType ToJointType(int type) {
  switch (type) {
    case ::urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case ::urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case ::urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    case ::urdf::Joint::FLOATING:
      return JointType::kFloating;
    case ::urdf::Joint::PLANAR:
      return JointType::kPlanar;
    default:
      return JointType::kFixed;
  }
}

// Line of each named <link> and <joint> element, and the links in document order.
struct ElementLines {
  std::vector<std::pair<std::string, int>> links;
  std::map<std::string, int> joint_lines;
};

// The line of the first DOCTYPE or ENTITY declaration, or 0. TinyXML skips a DOCTYPE and
// then finds no <robot>; entities could expand without bound. URDF needs neither.
int DeclarationLine(const std::string& xml) {
  for (const char* declaration : {"<!DOCTYPE", "<!ENTITY"}) {
    const size_t at = xml.find(declaration);
    if (at != std::string::npos)
      return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + at, '\n'));
  }
  return 0;
}

// The children URDF gives an element: each of `once` at most once (urdfdom reads the first
// and drops the rest), `many` any number of times.
struct ChildRule {
  const char* element;
  std::vector<std::string> once, many;
};
const std::vector<ChildRule>& ChildRules() {
  static const std::vector<ChildRule> rules = {
      {"joint",
       {"origin", "parent", "child", "axis", "calibration", "dynamics", "limit", "mimic",
        "safety_controller"},
       {}},
      {"link", {"inertial"}, {"visual", "collision"}},
      {"inertial", {"origin", "mass", "inertia"}, {}},
      {"visual", {"origin", "geometry", "material"}, {}},
      {"collision", {"origin", "geometry"}, {}},
  };
  return rules;
}

// urdfdom skips an element it does not know and keeps the first of one written twice, both
// in silence: a joint's <orgin> lost its offset (the tool 0.2 m lower), a second <mass> was
// dropped. Refused: a repeated single element, and an unknown one within a typo of a
// known one; other unknown elements are extensions (pybullet's <contact>) and stay.
void CheckChildren(const TiXmlElement& element, const std::string& source,
                   const std::string& field) {
  const auto rule = std::find_if(ChildRules().begin(), ChildRules().end(), [&](const ChildRule& r) {
    return element.ValueStr() == r.element;
  });
  if (rule == ChildRules().end()) return;
  std::vector<std::string> known = rule->once;
  known.insert(known.end(), rule->many.begin(), rule->many.end());
  std::map<std::string, int> seen;
  for (const TiXmlElement* c = element.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string name = c->ValueStr();
    const std::string at = field + "." + name;
    const bool is_known = std::find(known.begin(), known.end(), name) != known.end();
    if (!is_known && name.find(':') == std::string::npos) {
      const std::string nearest = NearestName(name, known);
      if (!nearest.empty()) {
        throw InputError(source, c->Row(), at,
                         "unknown element <" + name + ">: did you mean <" + nearest +
                             ">? (urdfdom would skip it, and the " + element.ValueStr() +
                             " would go without it)");
      }
    }
    const bool once = std::find(rule->once.begin(), rule->once.end(), name) != rule->once.end();
    if (once && !seen.emplace(name, c->Row()).second) {
      throw InputError(source, c->Row(), at,
                       "written twice (also on line " + std::to_string(seen.at(name)) +
                           "): urdfdom reads the first and drops this one; write it once");
    }
    if (is_known) CheckChildren(*c, source, at);
  }
}

// A robot is one tree: a second link that no joint has as its child (urdfdom: "Two root links
// found", without a line) is named with its line, and the way on.
void RequireOneRoot(const ElementLines& lines,
                    const std::map<std::string, std::pair<std::string, int>>& parent_of,
                    const std::string& source) {
  const std::pair<std::string, int>* root = nullptr;
  for (const auto& link : lines.links) {
    if (parent_of.count(link.first)) continue;
    if (root == nullptr) {
      root = &link;
      continue;
    }
    throw InputError(source, link.second, "link[" + link.first + "]",
                     "a second root: no joint has it as its child, and link '" + root->first +
                         "' (line " + std::to_string(root->second) +
                         ") is the root already; attach it with a joint, or remove it");
  }
}

ElementLines ReadElementLines(const std::string& xml, const std::string& source) {
  if (const int line = DeclarationLine(xml); line > 0) {
    throw InputError(source, line, "",
                     "DOCTYPE and ENTITY declarations are not supported in a URDF (lc3sim expands "
                     "no XML entities): remove them");
  }
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    // the row where the parser gave up, which for an unclosed tag or a missing end tag is
    // past the mistake (as any XML parser's is)
    throw InputError(source, document.ErrorRow(), "",
                     std::string("malformed XML: ") + document.ErrorDesc() +
                         " (found here; the mistake may be on an earlier line, e.g. a tag "
                         "without its '>' or an element never closed)");
  }
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) throw InputError(source, 1, "robot", "no <robot> element");
  ElementLines lines;
  std::map<std::string, std::pair<std::string, int>> parent_of;  // child link → (parent, line)
  std::map<std::string, int> first_line;                         // "link[a]" → its line
  bool every_joint_linked = true;  // else urdfdom names the joint without a parent or child
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;
    if (e->ValueStr() == "link" || e->ValueStr() == "joint") {
      const std::string field = e->ValueStr() + "[" + name + "]";
      CheckChildren(*e, source, field);
      // urdfdom says "joint 'j3' is not unique" without a line
      if (const auto [first, added] = first_line.emplace(field, e->Row()); !added) {
        throw InputError(source, e->Row(), field,
                         "a second " + e->ValueStr() + " named '" + name +
                             "' (the first is on line " + std::to_string(first->second) +
                             "): names must be unique");
      }
    }
    if (e->ValueStr() == "link") lines.links.emplace_back(name, e->Row());
    if (e->ValueStr() == "joint") {
      lines.joint_lines[name] = e->Row();
      const TiXmlElement* parent = e->FirstChildElement("parent");
      const TiXmlElement* child = e->FirstChildElement("child");
      const char* parent_link = parent ? parent->Attribute("link") : nullptr;
      const char* child_link = child ? child->Attribute("link") : nullptr;
      if (parent_link && child_link) parent_of[child_link] = {parent_link, e->Row()};
      every_joint_linked = every_joint_linked && parent_link && child_link;
    }
  }
  if (every_joint_linked) RequireOneRoot(lines, parent_of, source);
  // Joints that form a loop: say so here, before urdfdom builds (and leaks) a cyclic tree.
  for (const auto& [child, parent] : parent_of) {
    std::string link = child;
    for (size_t steps = 0; parent_of.count(link); ++steps) {
      link = parent_of.at(link).first;
      if (link == child || steps > parent_of.size()) {
        throw InputError(source, parent.second, "link[" + child + "]",
                         "the joints form a loop through this link");
      }
    }
  }
  return lines;
}

// The element urdfdom's errors name ("Joint [j2] is of type REVOLUTE but…", "Could not
// parse link element for Link [l2]"), as its field (`joint[j2]`) and line; {"robot", 0}
// when none names an element of the file.
std::pair<std::string, int> ElementNamedIn(const std::vector<std::string>& errors,
                                           const ElementLines& lines) {
  // The name in brackets after `marker` ("oint [": Joint or joint), or "".
  auto named = [](const std::string& error, const char* marker) -> std::string {
    const size_t open = error.find(marker);
    if (open == std::string::npos) return "";
    const size_t begin = open + std::strlen(marker);
    const size_t close = error.find(']', begin);
    return close == std::string::npos ? "" : error.substr(begin, close - begin);
  };
  for (const std::string& error : errors) {
    const std::string joint = named(error, "oint [");
    if (const auto found = lines.joint_lines.find(joint); found != lines.joint_lines.end()) {
      return {"joint[" + joint + "]", found->second};
    }
    const std::string link = named(error, "ink [");
    for (const auto& [name, line] : lines.links) {
      if (!link.empty() && name == link) return {"link[" + link + "]", line};
    }
  }
  return {"robot", 0};
}

// urdfdom's model of the text, or InputError with urdfdom's first error and, where its
// errors name one, the element's line.
::urdf::ModelInterfaceSharedPtr RunUrdfdom(const std::string& xml, const std::string& source,
                                           const ElementLines& lines) {
  // urdfdom reports through a process-wide console_bridge handler: serialise.
  static std::mutex console_mutex;
  ::urdf::ModelInterfaceSharedPtr urdf_model;
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(console_mutex);
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf_model = ::urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    errors = handler.errors();
  }
  // urdfdom returns a model after some errors, without the part it could not read (a
  // collision, an inertial left at zero): that is an error here too, not a silent change.
  if (!urdf_model || !errors.empty()) {
    const auto [field, line] = ElementNamedIn(errors, lines);
    const std::string verdict = urdf_model ? "urdfdom could not read part of the model (and "
                                             "would drop it): "
                                           : "urdfdom rejected the model: ";
    throw InputError(source, line, field,
                     verdict + (errors.empty() ? std::string("no reason given") : errors.front()));
  }
  return urdf_model;
}

Link ToLink(const std::string& name, const ::urdf::Link& urdf_link) {
  Link link;
  link.name = name;
  if (urdf_link.inertial) {
    const ::urdf::Inertial& in = *urdf_link.inertial;
    Inertial inertial;
    inertial.mass = in.mass;
    inertial.X_LC = ToIsometry(in.origin);
    inertial.I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    link.inertial = inertial;
  }
  for (const auto& visual : urdf_link.visual_array) {
    if (!visual || !visual->geometry) continue;
    Shape shape{ToIsometry(visual->origin), ToGeometry(*visual->geometry), std::nullopt};
    if (visual->material) {
      const ::urdf::Color& c = visual->material->color;
      shape.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    link.visuals.push_back(shape);
  }
  for (const auto& collision : urdf_link.collision_array) {
    if (!collision || !collision->geometry) continue;
    link.collisions.push_back(
        Shape{ToIsometry(collision->origin), ToGeometry(*collision->geometry), std::nullopt});
  }
  return link;
}

// urdfdom takes any number as a size: a negative or non-finite one describes no shape
// (the renderer would draw it inside out, Bullet's collision shape would be invalid).
void RequireValidSizes(const Link& link, const char* kind, const std::vector<Shape>& shapes,
                       const std::string& source) {
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Geometry& g = shapes[i].geometry;
    const std::string field =
        "link[" + link.name + "]." + kind + "[" + std::to_string(i) + "].geometry.";
    auto require = [&](double value, const char* attribute) {
      if (std::isfinite(value) && value >= 0.0) return;
      std::ostringstream got;
      got << value;
      throw InputError(source, link.line, field + attribute,
                       "a size must be finite and >= 0 [m], got " + got.str());
    };
    switch (g.type) {
      case Geometry::Type::kBox:
        for (int axis = 0; axis < 3; ++axis) require(g.box_size[axis], "box.size");
        break;
      case Geometry::Type::kCylinder:
        require(g.radius, "cylinder.radius");
        require(g.length, "cylinder.length");
        break;
      case Geometry::Type::kSphere:
        require(g.radius, "sphere.radius");
        break;
      case Geometry::Type::kMesh:
        for (int axis = 0; axis < 3; ++axis) {
          if (!std::isfinite(g.mesh_scale[axis]))
            throw InputError(source, link.line, field + "mesh.scale", "must be finite");
        }
        break;
    }
  }
}

// The links urdfdom built, in document order (the order users read them in).
std::vector<Link> ToLinks(const ::urdf::ModelInterface& urdf_model, const ElementLines& lines,
                          const std::string& source) {
  std::vector<Link> links;
  for (const auto& [name, line] : lines.links) {
    const auto found = urdf_model.links_.find(name);
    if (found == urdf_model.links_.end()) continue;
    links.push_back(ToLink(name, *found->second));
    links.back().line = line;
    RequireValidSizes(links.back(), "visual", links.back().visuals, source);
    RequireValidSizes(links.back(), "collision", links.back().collisions, source);
  }
  return links;
}

int LinkIndex(const std::vector<Link>& links, const std::string& name) {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Joint type, frame, axis and limits; parent_link and child_link index `links`.
Joint ToJoint(const std::string& name, int line, const ::urdf::Joint& urdf_joint,
              const std::vector<Link>& links, const std::string& source) {
  Joint joint;
  joint.name = name;
  joint.line = line;
  joint.type = ToJointType(urdf_joint.type);
  joint.parent_link = LinkIndex(links, urdf_joint.parent_link_name);
  joint.child_link = LinkIndex(links, urdf_joint.child_link_name);
  joint.X_PJ = ToIsometry(urdf_joint.parent_to_joint_origin_transform);
  Eigen::Vector3d axis(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
  const bool has_axis = joint.type == JointType::kRevolute ||
                        joint.type == JointType::kContinuous || joint.type == JointType::kPrismatic;
  if (has_axis && !(axis.norm() > 0.0)) {
    throw InputError(source, line, "joint[" + name + "].axis", "axis has zero length");
  }
  joint.axis = has_axis ? axis.normalized() : Eigen::Vector3d::UnitX();
  joint.lower = -kInf;
  joint.upper = kInf;
  joint.velocity = kInf;
  joint.effort = kInf;
  if (urdf_joint.limits) {
    if (joint.type != JointType::kContinuous) {
      joint.lower = urdf_joint.limits->lower;
      joint.upper = urdf_joint.limits->upper;
    }
    // Kept as written, so that a chain can refuse a velocity limit ≤ 0 or a negative effort
    // with this line (kinematics::MakeChain). An effort of 0 is how many URDFs say "not
    // given": unlimited, with a warning when a dynamic run drives the joint.
    joint.velocity = urdf_joint.limits->velocity;
    if (urdf_joint.limits->effort != 0.0) joint.effort = urdf_joint.limits->effort;
  }
  if (urdf_joint.mimic) {
    joint.mimic_joint = urdf_joint.mimic->joint_name;
    joint.mimic_multiplier = urdf_joint.mimic->multiplier;
    joint.mimic_offset = urdf_joint.mimic->offset;
  }
  return joint;
}

// The joints in document order; sets each child link's parent_joint.
std::vector<Joint> ToJoints(const ::urdf::ModelInterface& urdf_model, const ElementLines& lines,
                            std::vector<Link>& links, const std::string& source) {
  std::vector<std::pair<int, std::string>> joint_order;
  for (const auto& [name, joint] : urdf_model.joints_) {
    (void)joint;
    const auto line = lines.joint_lines.find(name);
    joint_order.emplace_back(line == lines.joint_lines.end() ? 0 : line->second, name);
  }
  std::sort(joint_order.begin(), joint_order.end());
  std::vector<Joint> joints;
  for (const auto& [line, name] : joint_order) {
    const Joint joint = ToJoint(name, line, *urdf_model.joints_.at(name), links, source);
    if (joint.parent_link >= 0 && joint.child_link >= 0) {
      links[joint.child_link].parent_joint = static_cast<int>(joints.size());
    }
    joints.push_back(joint);
  }
  return joints;
}

// Every link urdfdom knows must be one we read with its name (a nameless <link> slips
// through urdfdom), the tree needs a root, and every link must reach it (parent joints
// that form a loop would not). Returns the root's index.
int CheckTree(const ::urdf::ModelInterface& urdf_model, const std::vector<Link>& links,
              const std::vector<Joint>& joints, const std::string& source) {
  if (links.size() != urdf_model.links_.size()) {
    throw InputError(source, 0, "link", "every <link> needs a unique, non-empty name attribute");
  }
  const int root = urdf_model.getRoot() ? LinkIndex(links, urdf_model.getRoot()->name) : -1;
  if (root < 0) throw InputError(source, 0, "robot", "the model has no root link");
  for (size_t start = 0; start < links.size(); ++start) {
    int link = static_cast<int>(start);
    for (size_t steps = 0; link != root; ++steps) {
      const int j = links[link].parent_joint;
      if (j < 0 || steps > links.size()) {
        throw InputError(source, links[start].line, "link[" + links[start].name + "]",
                         "does not hang from the root link '" + links[root].name +
                             "' (joints form a loop or a second tree)");
      }
      link = joints[j].parent_link;
      if (link < 0) break;
    }
  }
  return root;
}

// At most kMaxElements links and joints (README, "What lc3sim guarantees"): robot arms
// have tens; chain and body-tree checks grow with the square of the count.
constexpr size_t kMaxElements = 1000;
void CheckElementCounts(const std::string& xml, const std::string& source) {
  for (const char* element : {"<link", "<joint"}) {
    size_t count = 0;
    for (size_t at = xml.find(element); at != std::string::npos; at = xml.find(element, at + 1))
      ++count;
    if (count > kMaxElements) {
      throw InputError(source, 0, element + 1,
                       "more than " + std::to_string(kMaxElements) + " elements (" +
                           std::to_string(count) + ")");
    }
  }
}

}  // namespace

RobotModel LoadUrdf(const std::string& path) {
  if (internal::IsXacroPath(path)) return ParseUrdf(internal::ExpandXacro(path), path);
  return ParseUrdf(ReadInputFile(path, InputLimits::kUrdfBytes, "URDF"), path);
}

RobotModel ParseUrdf(const std::string& xml, const std::string& source) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(source, 0, "", "URDF file is empty");
  }
  CheckElementCounts(xml, source);
  const ElementLines lines = ReadElementLines(xml, source);
  const ::urdf::ModelInterfaceSharedPtr urdf_model = RunUrdfdom(xml, source, lines);
  std::vector<Link> links = ToLinks(*urdf_model, lines, source);
  std::vector<Joint> joints = ToJoints(*urdf_model, lines, links, source);
  const int root = CheckTree(*urdf_model, links, joints, source);
  return RobotModel(urdf_model->getName(), source, std::move(links), std::move(joints), root);
}

}  // namespace lc3sim::urdf
