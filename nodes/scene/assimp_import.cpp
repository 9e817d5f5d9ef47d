#include "scene/assimp_import.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scene/collada_check.h"
#include "scene/gltf_animation.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace fs = std::filesystem;

const std::vector<std::string>& supported_scene_extensions() {
  static const std::vector<std::string> exts = {".gltf", ".glb", ".fbx", ".dae", ".obj"};
  return exts;
}

namespace {

glm::dmat4 to_glm(const aiMatrix4x4& m) {
  // Assimp is row-major with the translation in a4/b4/c4; glm is column-major.
  glm::dmat4 r;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) r[col][row] = m[row][col];
  return r;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

struct Builder {
  const aiScene* ai;
  Scene& scene;
  std::map<const aiNode*, int> node_index;

  void add_nodes(const aiNode* n, int parent) {
    SceneNode node;
    node.name = n->mName.C_Str();
    node.parent = parent;
    node.rest = to_glm(n->mTransformation);
    aiVector3D s, t;
    aiQuaternion q;
    n->mTransformation.Decompose(s, q, t);
    node.rest_translation = {t.x, t.y, t.z};
    node.rest_rotation = glm::dquat(q.w, q.x, q.y, q.z);
    node.rest_scale = {s.x, s.y, s.z};
    for (unsigned i = 0; i < n->mNumMeshes; ++i) node.meshes.push_back(n->mMeshes[i]);
    const int self = int(scene.nodes.size());
    node_index[n] = self;
    scene.nodes.push_back(std::move(node));
    for (unsigned i = 0; i < n->mNumChildren; ++i) add_nodes(n->mChildren[i], self);
  }

  // The UV channel the mesh's material samples its base colour (else diffuse) texture with; -1 if none.
  int material_uv_channel(const aiMesh* am) const {
    if (am->mMaterialIndex >= ai->mNumMaterials) return -1;
    const aiMaterial* mat = ai->mMaterials[am->mMaterialIndex];
    for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
      if (mat->GetTextureCount(type) == 0) continue;
      int channel = 0;  // Assimp's default when the file names none
      mat->Get(AI_MATKEY_UVWSRC(type, 0), channel);
      return channel;
    }
    return -1;
  }

  void add_mesh(const aiMesh* am) {
    SceneMesh m;
    m.name = am->mName.C_Str();
    if (am->mMaterialIndex < ai->mNumMaterials)
      m.material = ai->mMaterials[am->mMaterialIndex]->GetName().C_Str();
    // FBX and Collada meshes split by material arrive as consecutive meshes of one name.
    m.source_mesh = m.name;
    if (!scene.meshes.empty() && scene.meshes.back().name == m.name)
      m.primitive = scene.meshes.back().primitive + 1;
    const unsigned nv = am->mNumVertices;
    m.positions.resize(nv);
    for (unsigned v = 0; v < nv; ++v)
      m.positions[v] = {am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z};
    if (am->HasNormals()) {
      m.normals.resize(nv);
      for (unsigned v = 0; v < nv; ++v)
        m.normals[v] = {am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z};
    }
    const int texture_channel = material_uv_channel(am);
    for (unsigned set = 0; set < AI_MAX_NUMBER_OF_TEXTURECOORDS; ++set) {
      if (!am->HasTextureCoords(set)) continue;
      if (int(set) == texture_channel) m.texture_uv_set = int(m.uv_sets.size());
      std::vector<glm::vec2> uv(nv);
      for (unsigned v = 0; v < nv; ++v) uv[v] = {am->mTextureCoords[set][v].x, am->mTextureCoords[set][v].y};
      m.uv_sets.push_back(std::move(uv));
      m.uv_set_names.push_back(am->HasTextureCoordsName(set) ? am->GetTextureCoordsName(set)->C_Str() : "");
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices == 3)
        m.triangles.emplace_back(face.mIndices[0], face.mIndices[1], face.mIndices[2]);
    }
    if (am->HasBones()) {
      std::vector<std::vector<std::pair<uint32_t, float>>> per_vertex(nv);
      for (unsigned b = 0; b < am->mNumBones; ++b) {
        const aiBone* bone = am->mBones[b];
        const int node = scene.find_node(bone->mName.C_Str());
        if (node < 0)
          throw SceneError(SceneInput::Source,
                           "mesh '" + m.name + "': bone '" + bone->mName.C_Str() + "' has no node");
        m.bones.push_back({uint32_t(node), to_glm(bone->mOffsetMatrix)});
        for (unsigned w = 0; w < bone->mNumWeights; ++w) {
          const aiVertexWeight& vw = bone->mWeights[w];
          if (vw.mVertexId < nv && vw.mWeight != 0.f) per_vertex[vw.mVertexId].emplace_back(b, vw.mWeight);
        }
      }
      m.influence_offsets.push_back(0);
      for (const auto& list : per_vertex) {
        for (const auto& [b, w] : list) {
          m.influence_bones.push_back(b);
          m.influence_weights.push_back(w);
        }
        m.influence_offsets.push_back(uint32_t(m.influence_bones.size()));
      }
    }
    for (unsigned k = 0; k < am->mNumAnimMeshes; ++k) {
      const aiAnimMesh* anim = am->mAnimMeshes[k];
      std::vector<glm::vec3> delta(nv, glm::vec3(0.f));
      if (anim->mVertices && anim->mNumVertices == nv)  // Assimp stores target positions, not offsets
        for (unsigned v = 0; v < nv; ++v)
          delta[v] =
              glm::vec3(anim->mVertices[v].x, anim->mVertices[v].y, anim->mVertices[v].z) - m.positions[v];
      m.morph_deltas.push_back(std::move(delta));
      m.morph_names.push_back(anim->mName.C_Str());
      m.morph_default_weights.push_back(anim->mWeight);
    }
    scene.meshes.push_back(std::move(m));
  }

  // Assimp's own channels (FBX, Collada): linear between keys, slerp for rotations.
  void add_animations() {
    double t0 = 0, t1 = 0;
    bool any = false;
    auto span = [&](const Track& t) {
      if (t.empty()) return;
      t0 = any ? std::min(t0, t.times.front()) : t.times.front();
      t1 = any ? std::max(t1, t.times.back()) : t.times.back();
      any = true;
    };
    for (unsigned a = 0; a < ai->mNumAnimations; ++a) {
      const aiAnimation* anim = ai->mAnimations[a];
      // Ticks per second 0 means "not stated"; Assimp's own convention then is 25.
      const double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 25.0;
      for (unsigned c = 0; c < anim->mNumChannels; ++c) {
        const aiNodeAnim* ch = anim->mChannels[c];
        const int ni = scene.find_node(ch->mNodeName.C_Str());
        if (ni < 0) continue;
        SceneNode& n = scene.nodes[size_t(ni)];
        // A channel's keys, for a track the file has not filled yet (the first channel wins).
        auto copy_keys = [&](Track& t, uint32_t width, unsigned count, const auto* keys, auto values) {
          if (!t.empty() || count == 0) return;
          t.width = width;
          for (unsigned k = 0; k < count; ++k) {
            t.times.push_back(keys[k].mTime / tps);
            values(t.values, keys[k].mValue);
          }
          span(t);
        };
        auto xyz = [](std::vector<double>& v, const aiVector3D& x) { v.insert(v.end(), {x.x, x.y, x.z}); };
        copy_keys(n.translation, 3, ch->mNumPositionKeys, ch->mPositionKeys, xyz);
        copy_keys(n.rotation, 4, ch->mNumRotationKeys, ch->mRotationKeys,
                  [](std::vector<double>& v, const aiQuaternion& q) {
                    v.insert(v.end(), {q.x, q.y, q.z, q.w});
                  });
        copy_keys(n.scale, 3, ch->mNumScalingKeys, ch->mScalingKeys, xyz);
      }
      // Morph weight channels name the node (or mesh) they drive.
      for (unsigned c = 0; c < anim->mNumMorphMeshChannels; ++c) {
        const aiMeshMorphAnim* ch = anim->mMorphMeshChannels[c];
        int ni = scene.find_node(ch->mName.C_Str());
        if (ni < 0)
          for (size_t i = 0; i < scene.nodes.size() && ni < 0; ++i)
            for (uint32_t mi : scene.nodes[i].meshes)
              if (scene.meshes[mi].name == ch->mName.C_Str()) ni = int(i);
        if (ni < 0 || scene.nodes[size_t(ni)].meshes.empty() || !scene.nodes[size_t(ni)].weights.empty())
          continue;
        SceneNode& n = scene.nodes[size_t(ni)];
        const size_t targets = scene.meshes[n.meshes[0]].morph_deltas.size();
        if (targets == 0) continue;
        n.weights.width = uint32_t(targets);
        for (unsigned k = 0; k < ch->mNumKeys; ++k) {
          const aiMeshMorphKey& key = ch->mKeys[k];
          n.weights.times.push_back(key.mTime / tps);
          std::vector<double> w(targets, 0.0);
          for (unsigned j = 0; j < key.mNumValuesAndWeights; ++j)
            if (key.mValues[j] < targets) w[key.mValues[j]] = key.mWeights[j];
          n.weights.values.insert(n.weights.values.end(), w.begin(), w.end());
        }
        span(n.weights);
      }
    }
    scene.time_begin = any ? t0 : 0;
    scene.time_end = any ? t1 : 0;
  }
};

// FBX states its frame rate in the scene metadata: "FrameRate" is the FBX TimeMode enum,
// "CustomFrameRate" the rate when the mode is custom.
double metadata_fps(const aiScene* ai) {
  if (!ai->mMetaData) return 0;
  int32_t mode = -1;
  float custom = 0;
  double custom_d = 0;
  ai->mMetaData->Get("FrameRate", mode);
  if (!ai->mMetaData->Get("CustomFrameRate", custom) && ai->mMetaData->Get("CustomFrameRate", custom_d))
    custom = float(custom_d);
  static const double modes[] = {0,     120, 100, 60, 50, 48, 30,    30,    29.97,
                                 29.97, 25,  24,  0,  96, 72, 59.94, 119.88};
  if (mode == 14 && custom > 0) return custom;  // eCustom
  if (mode >= 1 && mode < int(std::size(modes)) && modes[mode] > 0) return modes[mode];
  return 0;
}

// glTF primitives as the file names them. Assimp numbers its meshes in the order the scene reaches
// them (BoxAnimated's scene lists node 3, which carries mesh 1, first), so a mesh is named through the
// node that carries it: Assimp gives that node the mesh's primitives in order. Where the node or its
// primitive count does not match (a primitive of points dropped), the importer's names stay.
void name_gltf_parts(const GltfDocument& doc, Scene& scene) {
  const std::vector<int> map = match_gltf_nodes(doc, scene);
  for (size_t g = 0; g < map.size(); ++g) {
    const int i = g < doc.node_mesh.size() ? doc.node_mesh[g] : -1;
    if (map[g] < 0 || i < 0 || size_t(i) >= doc.mesh_names.size()) continue;
    const auto& placed = scene.nodes[size_t(map[g])].meshes;
    const auto& materials = doc.primitive_materials[size_t(i)];
    if (placed.size() != materials.size()) continue;
    for (size_t p = 0; p < placed.size(); ++p) {
      SceneMesh& m = scene.meshes[placed[p]];
      m.source_mesh = doc.mesh_names[size_t(i)];
      m.primitive = uint32_t(p);
      m.material = materials[p];
    }
  }
}

// FBX: UnitScaleFactor is centimetres per unit (Assimp leaves the geometry in file units). Collada:
// Assimp scales the root by <unit meter>, so the imported scene is in metres. OBJ declares nothing.
void declared_unit(const aiScene* ai, const std::string& ext, Scene& scene) {
  if (ext == ".fbx") {
    double cm = 0;
    float cm_f = 0;
    if (ai->mMetaData && !ai->mMetaData->Get("UnitScaleFactor", cm) &&
        ai->mMetaData->Get("UnitScaleFactor", cm_f))
      cm = cm_f;
    if (cm > 0 && std::isfinite(cm)) {
      scene.metres_per_unit = cm * 0.01;
      std::ostringstream s;
      s << "FBX: UnitScaleFactor " << cm << " (" << cm << " cm per unit)";
      scene.unit_source = s.str();
    }
  } else if (ext == ".dae") {
    scene.metres_per_unit = 1.0;
    scene.unit_source = "Collada: <unit> applied by the importer (metres)";
  }
}

}  // namespace

std::shared_ptr<Scene> import_scene_file(const fs::path& file, const ImportOptions& options) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw SceneError(SceneInput::Source, "file not found: '" + file.string() + "'");
  if (fs::is_directory(file, ec))
    throw SceneError(SceneInput::Source, "'" + file.string() + "' is a folder, not a scene file");
  {
    std::ifstream probe(file, std::ios::binary);
    if (!probe || probe.peek() == std::ifstream::traits_type::eof())
      throw SceneError(SceneInput::Source, "cannot read '" + file.string() + "' (unreadable or empty)");
  }
  const std::string ext = lower(file.extension().string());
  const auto& exts = supported_scene_extensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end())
    throw SceneError(
        SceneInput::Source,
        "unsupported scene file extension '" + ext +
            "' (supported: .gltf, .glb, .fbx, .dae, .obj, OBJ sequences name.####.obj, builtin:NAME)");
  if (!(options.fps >= 0) || !std::isfinite(options.fps)) throw SceneError(SceneInput::Fps, "must be >= 0");
  const bool gltf = ext == ".gltf" || ext == ".glb";

  Assimp::Importer importer;
  // No $AssimpFbx$ helper nodes between a node and its parent: one node per FBX model.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Collada: node names as the artist sees them (name="rig:arm"), not the XML ids ("rig_arm").
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                   aiProcess_ValidateDataStructure;
  // glTF is already indexed: keeping its vertex order lets vertex ids match the file. FBX, Collada
  // and OBJ arrive with one vertex per face corner; joining makes vertices surface points again.
  if (!gltf) flags |= aiProcess_JoinIdenticalVertices;
  if (gltf) check_gltf_layout(file);              // before Assimp, which trusts the file's offsets
  if (ext == ".dae") check_collada_layout(file);  // before Assimp's Collada parser
  const aiScene* ai = importer.ReadFile(file.string(), flags);
  if (!ai || !ai->mRootNode)
    throw SceneError(SceneInput::Source,
                     "cannot import '" + file.filename().string() + "': " + importer.GetErrorString());

  auto scene = std::make_shared<Scene>();
  scene->source = file.string();
  Builder b{ai, *scene, {}};
  b.add_nodes(ai->mRootNode, -1);
  for (unsigned m = 0; m < ai->mNumMeshes; ++m) b.add_mesh(ai->mMeshes[m]);
  double file_fps = 0;
  if (gltf) {
    const GltfDocument doc = read_gltf_document(file);
    apply_gltf_animations(doc, *scene);
    name_gltf_parts(doc, *scene);
    file_fps = scene->key_frame_rate();
    scene->metres_per_unit = 1.0;
    scene->unit_source = "glTF: metres";
  } else {
    b.add_animations();
    file_fps = ext == ".fbx" ? metadata_fps(ai) : 0;
    if (file_fps == 0) file_fps = scene->key_frame_rate();
    declared_unit(ai, ext, *scene);
  }
  scene->fps_from_file = file_fps > 0;
  scene->fps = options.fps > 0 ? options.fps : (file_fps > 0 ? file_fps : kDefaultFps);
  validate_scene(*scene);
  return scene;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
