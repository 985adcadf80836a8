// Multi-Scale AO (Hoang & Low 2012) as a wrapper: any base technique runs at every level of a
// depth (and normal) pyramid; coarse levels catch far occluders cheaply, fine levels the detail,
// and the levels are blurred, upsampled with a bilateral filter and combined.
#include <aolab/host.hpp>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

using namespace aolab;

constexpr const char* kCombineModes[] = {"weighted", "hoang_low"};
constexpr double kStudyWeights[] = {1.0, 0.5, 0.3, 0.3, 0.3};

constexpr ParamInfo kParams[] = {
    {"levels", "Levels", ParamType::Int, 5, 1, 8, "", ParamRole::Cost,
     "Resolution levels the base runs at, each half the size of the one above (not a base's depth pyramid "
     "`levels`); 1 runs the base alone at full resolution."},
    {"combine", "Combine", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality,
     "weighted sums per-level occlusion times its weight (the study); hoang_low combines the maximum and the "
     "mean of the levels (the paper).",
     kCombineModes, std::size(kCombineModes)},
    {"weights", "Level weights", ParamType::FloatList, 0, 0.0, 4.0, "", ParamRole::Quality,
     "weighted mode: occlusion weight of each level, finest first; the last repeats for further levels.",
     nullptr, 0, kStudyWeights, std::size(kStudyWeights)},
    {"blur", "Blur levels", ParamType::Bool, 1, 0, 1, "", ParamRole::Quality,
     "Blurs every level but the finest (depth-aware) before it is upsampled."},
    {"merge_threshold", "Merge threshold", ParamType::Float, 0.05, 0.0, 1.0, "", ParamRole::Quality,
     "Pyramid: a 2x2 block this close to planar (relative, in 1/z) merges to its centre, else keeps its second "
     "nearest depth."},
    {"depth_tolerance", "Upsampling depth tolerance", ParamType::Float, 0.1, 0.001, 1.0, "", ParamRole::Quality,
     "Relative depth difference at which a coarse texel stops contributing to a fine pixel."},
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, true, "View-space normals; needed when the base reads them."},
};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."}};

struct Level {
  Texture depth, normal, ao;
};

class Mssao final : public Pass {
 public:
  Mssao(Host& host, const PassSetup& setup)
      : host_(host), params_(*setup.params), base_(host.create_child(setup.base_plugin, *setup.base_params)),
        with_normals_(reads_normals(base_->plugin())) {
    std::vector<std::string> defines;
    if (with_normals_) defines.push_back("WITH_NORMALS");
    downsample_ = host.program("mssao/downsample.frag", defines);
    if (params_.choice("combine") == "hoang_low") defines.push_back("HOANG_LOW");
    for (bool final_level : {false, true})
      for (bool coarser : {false, true}) {
        std::vector<std::string> variant = defines;
        if (final_level) variant.push_back("FINAL");
        if (coarser) variant.push_back("COARSER");
        combine_[final_level][coarser] = host.program("mssao/combine.frag", variant);
      }
    if (params_.flag("blur")) blur_ = host.create_child("blur", level_blur_params(host));
  }

  void execute(Frame& frame) override {
    std::vector<Level> levels = build_pyramid(frame);
    Texture carry;  // the combined coarser levels
    for (int l = static_cast<int>(levels.size()) - 1; l >= 0; --l) {
      host_.begin_section("level " + std::to_string(l));
      Level& level = levels[l];
      compute_ao(frame, level, l);
      host_.inspect("level" + std::to_string(l), level.ao);
      carry = combine(frame, levels, l, carry);
      host_.end_section();
    }
    release(levels);
  }

 private:
  static bool reads_normals(const PluginDescriptor& base) {
    for (std::uint32_t i = 0; i < base.input_count; ++i)
      if (std::string_view(base.inputs[i].name) == "normal") return true;
    return false;
  }

  static ParamValues level_blur_params(Host& host) {
    const PluginDescriptor* blur = host.find_plugin("blur");
    if (!blur) throw std::runtime_error("mssao: the 'blur' plugin is needed to blur levels (or set blur: false)");
    ParamValues params = ParamValues::defaults(*blur);
    set_choice(params, "mode", "bilateral");
    params.values[params.index_of("radius")] = {2};
    return params;
  }

  // Sets the Enum parameter `id` to the choice named `choice`, found among those its plugin declares.
  static void set_choice(ParamValues& params, std::string_view id, std::string_view choice) {
    const int index = params.index_of(id);
    const ParamInfo& info = params.plugin->params[index];
    const char* const* const end = info.choices + info.choice_count;
    const char* const* const found = std::find_if(info.choices, end, [&](const char* name) { return name == choice; });
    if (found == end)
      throw std::runtime_error("mssao: plugin '" + std::string(params.plugin->id) + "' has no " + std::string(id) +
                               " '" + std::string(choice) + "'");
    params.values[index] = {static_cast<double>(found - info.choices)};
  }

  std::vector<Level> build_pyramid(Frame& frame) {
    std::vector<Level> levels{{frame.input("depth"), frame.input("normal"), {}}};
    host_.begin_section("pyramid");
    for (int l = 1; l < params_.integer("levels"); ++l) {
      const Level& finer = levels.back();
      const int width = std::max(1, (finer.depth.width + 1) / 2), height = std::max(1, (finer.depth.height + 1) / 2);
      Level coarser{host_.acquire(Format::R32F, width, height), {}, {}};
      if (with_normals_) coarser.normal = host_.acquire(Format::RGBA16F, width, height);
      DrawArgs args{.textures = {{"source_depth", finer.depth}, {"source_normal", finer.normal}},
                    .targets = {coarser.depth}};
      if (with_normals_) args.targets.push_back(coarser.normal);
      host_.fullscreen(frame, downsample_, args);
      levels.push_back(coarser);
    }
    host_.end_section();
    return levels;
  }

  void compute_ao(const Frame& frame, Level& level, int index) {
    level.ao = host_.acquire(Format::R16F, level.depth.width, level.depth.height);
    std::vector<NamedTexture> inputs{{"depth", level.depth}};
    if (with_normals_) inputs.push_back({"normal", level.normal});
    base_->execute(*frame.camera, inputs, std::vector<NamedTexture>{{"ao", level.ao}});
    if (!blur_ || index == 0) return;  // the finest level stays sharp, as in the paper
    const Texture blurred = host_.acquire(Format::R16F, level.depth.width, level.depth.height);
    blur_->execute(*frame.camera, std::vector<NamedTexture>{{"ao", level.ao}, {"depth", level.depth}},
                   std::vector<NamedTexture>{{"ao", blurred}});
    host_.release(level.ao);
    level.ao = blurred;
  }

  // Merges level `index` with `carry` (the coarser levels, or nothing at the coarsest) into a new
  // carry, or at the finest level into the frame's output.
  Texture combine(const Frame& frame, const std::vector<Level>& levels, int index, Texture carry) {
    const Level& level = levels[index];
    const bool final_level = index == 0;
    const Texture target = final_level ? frame.output("ao") : host_.acquire(Format::RGBA16F, level.depth.width, level.depth.height);
    DrawArgs args{.textures = {{"ao", level.ao}, {"depth", level.depth}, {"normal", level.normal}},
                  .targets = {target},
                  .uniforms = {{"u_weight", weight(index)}, {"u_levels", static_cast<int>(levels.size())}}};
    if (carry) {
      args.textures.push_back({"coarse_depth", levels[index + 1].depth});
      args.textures.push_back({"coarse_carry", carry});
    }
    host_.fullscreen(frame, combine_[final_level][static_cast<bool>(carry)], args);
    if (carry) host_.release(carry);
    return target;
  }

  float weight(int level) const {
    const std::vector<double>& weights = params_.list("weights");
    if (weights.empty()) return 1.0f;
    return static_cast<float>(weights[std::min<std::size_t>(level, weights.size() - 1)]);
  }

  void release(const std::vector<Level>& levels) {
    for (std::size_t l = 0; l < levels.size(); ++l) {
      host_.release(levels[l].ao);
      if (l == 0) continue;  // level 0 is the frame's input
      host_.release(levels[l].depth);
      if (with_normals_) host_.release(levels[l].normal);
    }
  }

  Host& host_;
  const ParamValues& params_;
  std::unique_ptr<ChildPass> base_;
  std::unique_ptr<ChildPass> blur_;
  bool with_normals_;
  ProgramId downsample_ = 0;
  ProgramId combine_[2][2] = {};  // [finest level][has a coarser level]
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "mssao",
    .version = "1.0",
    .summary = "Multi-scale AO (Hoang & Low 2012) over any base technique: a pyramid, AO per level, combined.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_pass<Mssao>, .destroy = destroy_pass,
    .wraps_base = true};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
