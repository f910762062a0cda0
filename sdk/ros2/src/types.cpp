#include <catsim/ros2/types.hpp>

#include <catsim/error.hpp>

#include <openssl/evp.h>

#include <map>
#include <memory>
#include <mutex>

namespace catsim::ros2 {

namespace {

// ROS 2's changes to ROS 1 types, as data: fields it dropped and fields it renamed
struct Rename {
  const char* type;  // ROS 1 name
  const char* field;
  const char* to;  // nullptr: dropped
};
constexpr Rename kChanges[] = {
    {"std_msgs/Header", "seq", nullptr},  {"sensor_msgs/CameraInfo", "D", "d"}, {"sensor_msgs/CameraInfo", "K", "k"},
    {"sensor_msgs/CameraInfo", "R", "r"}, {"sensor_msgs/CameraInfo", "P", "p"},
};

// fields ROS 2 added to a ROS 1 type: after ROS 1's field `after`, of types ROS 1 lacks (catsim
// sends them empty and skips what a ROS 2 node puts in them). visualization_msgs/Marker got a
// texture and a mesh file in Humble
struct Added {
  const char* type;   // ROS 1 name
  const char* after;  // the ROS 1 field they follow
  std::vector<Field> fields;
};
const std::vector<Added>& added() {
  static const std::vector<Added> a = {
      {"visualization_msgs/Marker",
       "colors",
       {{"texture_resource", kString, 0, "", nullptr},
        {"texture", kNested, 0, "sensor_msgs/msg/CompressedImage", nullptr},
        {"uv_coordinates", static_cast<uint8_t>(kNested + kUnboundedSequenceOffset), 0,
         "visualization_msgs/msg/UVCoordinate", nullptr}}},
      {"visualization_msgs/Marker",
       "mesh_resource",
       {{"mesh_file", kNested, 0, "visualization_msgs/msg/MeshFile", nullptr}}},
  };
  return a;
}
// the ROS 2 types those fields hold, which no catsim type is
std::vector<TypeDescription> ros2OnlyTypes() {
  return {
      {"sensor_msgs/msg/CompressedImage",
       {{"header", kNested, 0, "std_msgs/msg/Header", nullptr},
        {"format", kString, 0, "", nullptr},
        {"data", static_cast<uint8_t>(kUInt8 + kUnboundedSequenceOffset), 0, "", nullptr}}},
      {"visualization_msgs/msg/UVCoordinate", {{"u", kFloat, 0, "", nullptr}, {"v", kFloat, 0, "", nullptr}}},
      {"visualization_msgs/msg/MeshFile",
       {{"filename", kString, 0, "", nullptr},
        {"data", static_cast<uint8_t>(kUInt8 + kUnboundedSequenceOffset), 0, "", nullptr}}},
  };
}

const Rename* change(const std::string& type, const std::string& field) {
  for (const Rename& r : kChanges)
    if (type == r.type && field == r.field) return &r;
  return nullptr;
}

uint8_t scalarId(msg::Kind k) {
  switch (k) {
    case msg::Kind::kBool:
      return kBoolean;
    case msg::Kind::kInt8:
      return kInt8;
    case msg::Kind::kUInt8:
      return kUInt8;
    case msg::Kind::kInt16:
      return kInt16;
    case msg::Kind::kUInt16:
      return kUInt16;
    case msg::Kind::kInt32:
      return kInt32;
    case msg::Kind::kUInt32:
      return kUInt32;
    case msg::Kind::kInt64:
      return kInt64;
    case msg::Kind::kUInt64:
      return kUInt64;
    case msg::Kind::kFloat32:
      return kFloat;
    case msg::Kind::kFloat64:
      return kDouble;
    case msg::Kind::kString:
    case msg::Kind::kVarString:
      return kString;
    default:
      return kNested;  // struct, time, duration
  }
}

TypeDescription builtinTime(const char* name) {
  TypeDescription t;
  t.name = name;
  t.fields.push_back({"sec", kInt32, 0, "", nullptr});
  t.fields.push_back({"nanosec", kUInt32, 0, "", nullptr});
  return t;
}

TypeDescription build(const msg::TypeInfo& t, std::map<std::string, TypeDescription>& refs) {
  TypeDescription out;
  out.name = ros2Name(t.name);
  for (const msg::Field& f : t.fields) {
    const Rename* ch = change(t.name, f.name);
    if (ch && !ch->to) continue;
    Field d;
    d.name = ch ? ch->to : f.name;
    d.from = &f;
    d.type_id = scalarId(f.kind);
    if (f.kind == msg::Kind::kStruct) {
      d.nested = ros2Name(f.nested()->name);
      if (!refs.count(d.nested)) {
        refs[d.nested] = {};  // claimed first: a type met again on the way is not built twice
        refs[d.nested] = build(*f.nested(), refs);
      }
    } else if (f.kind == msg::Kind::kTime || f.kind == msg::Kind::kDuration) {
      d.nested = f.kind == msg::Kind::kTime ? "builtin_interfaces/msg/Time" : "builtin_interfaces/msg/Duration";
      if (!refs.count(d.nested)) refs[d.nested] = builtinTime(d.nested.c_str());
    }
    if (f.fixed_count) {
      d.type_id = static_cast<uint8_t>(d.type_id + kArrayOffset);
      d.capacity = f.fixed_count;
    } else if (f.var_array) {
      d.type_id = static_cast<uint8_t>(d.type_id + kUnboundedSequenceOffset);
    }
    out.fields.push_back(std::move(d));
    for (const Added& a : added())
      if (std::string(t.name) == a.type && std::string(f.name) == a.after)
        for (const Field& extra : a.fields) {
          out.fields.push_back(extra);
          if (!extra.nested.empty() && !refs.count(extra.nested))
            for (auto& only : ros2OnlyTypes())
              if (only.name == extra.nested) refs[only.name] = only;
        }
  }
  return out;
}

void jsonString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

void jsonType(std::string& out, const TypeDescription& t) {
  out += "{\"type_name\": ";
  jsonString(out, t.name);
  out += ", \"fields\": [";
  for (size_t i = 0; i < t.fields.size(); ++i) {
    const Field& f = t.fields[i];
    if (i) out += ", ";
    out += "{\"name\": ";
    jsonString(out, f.name);
    out += ", \"type\": {\"type_id\": " + std::to_string(f.type_id) + ", \"capacity\": " + std::to_string(f.capacity) +
           ", \"string_capacity\": " + std::to_string(f.string_capacity) + ", \"nested_type_name\": ";
    jsonString(out, f.nested);
    out += "}}";
  }
  out += "]}";
}

}  // namespace

std::string ros2Name(const std::string& ros1_name) {
  auto slash = ros1_name.find('/');
  if (slash == std::string::npos) throw Error("'" + ros1_name + "' is not a ROS type name (package/Type)");
  return ros1_name.substr(0, slash) + "/msg/" + ros1_name.substr(slash + 1);
}

std::string hashInput(const TypeDescription& type, const std::vector<TypeDescription>& referenced) {
  std::string out = "{\"type_description\": ";
  jsonType(out, type);
  out += ", \"referenced_type_descriptions\": [";
  for (size_t i = 0; i < referenced.size(); ++i) {
    if (i) out += ", ";
    jsonType(out, referenced[i]);
  }
  return out + "]}";
}

std::string typeHash(const TypeDescription& type, const std::vector<TypeDescription>& referenced) {
  std::string text = hashInput(type, referenced);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  if (EVP_Digest(text.data(), text.size(), md, &n, EVP_sha256(), nullptr) != 1 || n != 32)
    throw Error("SHA-256 failed for the type hash of " + type.name);
  static const char* kHex = "0123456789abcdef";
  std::string out = "RIHS01_";
  for (unsigned int i = 0; i < n; ++i) {
    out += kHex[md[i] >> 4];
    out += kHex[md[i] & 15];
  }
  return out;
}

const Description& describe(const msg::TypeInfo& type) {
  static std::mutex m;
  static std::map<const msg::TypeInfo*, std::unique_ptr<Description>> cache;
  std::lock_guard lock(m);
  auto& slot = cache[&type];
  if (slot) return *slot;
  auto d = std::make_unique<Description>();
  std::map<std::string, TypeDescription> refs;
  d->type = build(type, refs);
  d->name = d->type.name;
  refs.erase(d->name);
  for (auto& [name, t] : refs) d->referenced.push_back(std::move(t));  // the map's order: by name
  auto slash = d->name.find('/');
  d->dds_name = d->name.substr(0, slash) + "::msg::dds_::" + d->name.substr(d->name.rfind('/') + 1) + "_";
  d->hash = typeHash(d->type, d->referenced);
  slot = std::move(d);
  return *slot;
}

const Description& participantEntitiesInfo(bool legacy_gid) {
  static std::mutex m;
  static std::unique_ptr<Description> cache[2];
  std::lock_guard lock(m);
  auto& slot = cache[legacy_gid ? 1 : 0];
  if (slot) return *slot;
  auto d = std::make_unique<Description>();
  TypeDescription gid{"rmw_dds_common/msg/Gid",
                      {{"data", static_cast<uint8_t>(kUInt8 + kArrayOffset), legacy_gid ? 24u : 16u, "", nullptr}}};
  TypeDescription node{"rmw_dds_common/msg/NodeEntitiesInfo", {}};
  node.fields.push_back({"node_namespace", kBoundedString, 0, "", nullptr, 256});
  node.fields.push_back({"node_name", kBoundedString, 0, "", nullptr, 256});
  node.fields.push_back({"reader_gid_seq", static_cast<uint8_t>(kNested + kUnboundedSequenceOffset), 0, gid.name});
  node.fields.push_back({"writer_gid_seq", static_cast<uint8_t>(kNested + kUnboundedSequenceOffset), 0, gid.name});
  d->type.name = d->name = "rmw_dds_common/msg/ParticipantEntitiesInfo";
  d->type.fields.push_back({"gid", kNested, 0, gid.name});
  d->type.fields.push_back(
      {"node_entities_info_seq", static_cast<uint8_t>(kNested + kUnboundedSequenceOffset), 0, node.name});
  d->referenced = {gid, node};  // sorted by name
  d->dds_name = "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_";
  d->hash = typeHash(d->type, d->referenced);
  slot = std::move(d);
  return *slot;
}

}  // namespace catsim::ros2
