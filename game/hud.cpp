#include "game/hud.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "game/walk_toggles.hpp"

namespace fovea::game {
namespace {

// ImGui's default font (ProggyClean) is 13 px; the HUD rasterises it at 11 px
// and scales the paddings to match, so the picture stays visible.
constexpr float kFontPx = 11.0f;
constexpr float kItemWidthPx = 150.0f;     // sliders, combos and the frame graph
constexpr float kHalfItemWidthPx = 90.0f;  // two sliders a row

// Records the current window's rectangle (between Begin and End).
void recordWindow(std::vector<ScreenRect>& drawn, const char* name) {
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  drawn.push_back({.name = name,
                   .minPx = glm::dvec2(pos.x, pos.y),
                   .maxPx = glm::dvec2(pos.x + size.x, pos.y + size.y)});
}

}  // namespace

const char* const kWalkHelp =
    "fovea-walk keys:\n"
    "  W A S D / arrows  walk        Shift  run      right mouse held  look around\n"
    "  J L / I K         turn / look up and down (keyboard)\n"
    "  0                 walk        1..9   camera paths (the switch blends)\n"
    "  M                 AO mode off -> full -> gaze -> multirate   B  A/B flip full <-> gaze\n"
    "  E                 AO estimator hemisphere <-> gtao   T  temporal accumulation on/off\n"
    "  [ ]               Nmax down / up                V  view final/.../rate/history\n"
    "  G                 gaze cursor  P  screenshot    F11 fullscreen  F9 vsync\n"
    "  Tab               HUD on/off   F1 HUD sections all open / all closed\n"
    "  H                 this help    Esc quit\n"
    "Look at a candle for 0.6 s to light it.\n";

core::Result<std::unique_ptr<Hud>> Hud::create(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the player's files
  ImGui::StyleColorsDark();
  ImFontConfig font;
  font.SizePixels = kFontPx;
  ImGui::GetIO().Fonts->AddFontDefault(&font);
  ImGui::GetStyle().ScaleAllSizes(kFontPx / 13.0f);
  // install_callbacks: the backend chains to any callbacks already set.
  if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) {
    ImGui::DestroyContext();
    return core::fail("HUD: ImGui's GLFW backend did not initialise");
  }
  if (!ImGui_ImplOpenGL3_Init("#version 450 core")) {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return core::fail("HUD: ImGui's OpenGL 3 backend did not initialise");
  }
  return std::unique_ptr<Hud>(new Hud());
}

Hud::~Hud() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool Hud::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

bool Hud::section(const char* name) {
  if (openAll_) ImGui::SetNextItemOpen(*openAll_);
  const bool open = ImGui::CollapsingHeader(name);
  everyOpen_ = everyOpen_ && open;
  return open;
}

void Hud::draw(HudModel& m) {
  frameMs_[next_] = static_cast<float>(m.frameMs);
  next_ = (next_ + 1) % frameMs_.size();
  drawn_.clear();
  everyOpen_ = true;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  if (visible_) {
    ImGui::SetNextWindowPos(ImVec2(6, 6), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("fovea-walk", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(kItemWidthPx);
    ImGui::Text("%.0f fps, %.2f ms", m.frameMs > 0.0 ? 1000.0 / m.frameMs : 0.0, m.frameMs);
    ImGui::PlotLines("##frame", frameMs_.data(), static_cast<int>(frameMs_.size()),
                     static_cast<int>(next_), "frame ms", 0.0f,
                     std::max(33.0f, *std::max_element(frameMs_.begin(), frameMs_.end())),
                     ImVec2(kItemWidthPx, 26));
    auto& ao = m.settings->ao;
    // The state at a glance, so the compact HUD still says what is on screen.
    ImGui::Text("AO %s, %s, %.1f samples/px", passes::aoModeName(m.effectiveAo),
                passes::aoEstimatorName(ao.estimator), m.meanSamples);
    if (m.timings && section("GPU passes")) {
      ImGui::Text("frame %llu, %s", static_cast<unsigned long long>(m.timings->frame),
                  gpu::timingModeName(m.timings->mode));
      // Two passes a row: the open HUD then fits a 540-row window.
      if (ImGui::BeginTable("passes", 4, ImGuiTableFlags_SizingFixedFit)) {
        for (const auto& pass : m.timings->passes) {
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(pass.name.c_str());
          ImGui::TableNextColumn();
          ImGui::Text("%7.2f ms", pass.milliseconds);
        }
        ImGui::EndTable();
      }
      ImGui::Text("total %.2f ms", m.timings->totalMs());
    }
    if (section("Ambient occlusion")) {
      // Two controls a row where they fit, so the open section stays short.
      int mode = static_cast<int>(ao.mode);
      ImGui::RadioButton("off", &mode, static_cast<int>(passes::AoMode::off));
      ImGui::SameLine();
      ImGui::RadioButton("full", &mode, static_cast<int>(passes::AoMode::full));
      ImGui::SameLine();
      ImGui::RadioButton("gaze", &mode, static_cast<int>(passes::AoMode::gaze));
      ImGui::SameLine();
      ImGui::RadioButton("multirate", &mode, static_cast<int>(passes::AoMode::multirate));
      ao.mode = static_cast<passes::AoMode>(mode);
      ImGui::SameLine();
      if (ImGui::Button("A/B (B)"))
        ao.mode = ao.mode == passes::AoMode::gaze ? passes::AoMode::full : passes::AoMode::gaze;
      ImGui::PushItemWidth(kHalfItemWidthPx);
      auto& f = ao.foveation;
      ImGui::SliderInt("Nmax", &f.maxSamples, 1, 64);
      ImGui::SameLine();
      ImGui::SliderInt("Nmin", &f.minSamples, 1, f.maxSamples);
      f.minSamples = std::min(f.minSamples, f.maxSamples);
      float scale = static_cast<float>(f.scale);
      ImGui::SliderFloat("s", &scale, 1.0f, 8.0f, "%.2f");
      f.scale = scale;
      ImGui::SameLine();
      ImGui::SliderFloat("radius m", &ao.radiusM, 0.05f, 2.0f, "%.2f");
      ImGui::SliderFloat("intensity", &ao.intensity, 0.0f, 4.0f, "%.2f");
      ImGui::SameLine();
      ImGui::Checkbox("blur", &ao.blur);
      ImGui::SameLine();
      ImGui::Checkbox("temporal (T)", &ao.temporal.enabled);
      ImGui::PopItemWidth();
      // In the enum's order, named as the scene file and the options name them.
      const char* const estimators[] = {passes::aoEstimatorName(passes::AoEstimator::hemisphere),
                                        passes::aoEstimatorName(passes::AoEstimator::gtao)};
      int estimator = static_cast<int>(ao.estimator);
      ImGui::Combo("estimator (E)", &estimator, estimators, IM_ARRAYSIZE(estimators));
      ao.estimator = static_cast<passes::AoEstimator>(estimator);
    }
    if (section("Gaze and display")) {
      ImGui::Text("source: %s", m.gazeSource.c_str());
      ImGui::Text("%s at (%.0f, %.0f) px, %.0f deg/s, age %.0f ms",
                  m.gaze.valid ? gaze::gazeStateName(m.gaze.state) : "lost", m.gaze.positionPx.x,
                  m.gaze.positionPx.y, m.gaze.velocityDegPerSec, 1000.0 * m.gaze.ageSec);
      ImGui::Text("fovea x%.1f%s%s", m.fovea.adjustment.scaleMultiplier,
                  m.fovea.adjustment.fullQuality ? ", full quality (fallback)" : "",
                  m.fovea.adjustment.atScreenCentre ? ", centre foveation" : "");
      ImGui::TextWrapped("display: %s", foveation::describe(m.display).c_str());
    }
    if (section("View")) {
      int view = static_cast<int>(*m.view);
      ImGui::Combo("debug view", &view,
                   "final\0AO\0ROI mask\0sample heat map\0rate tiles\0history weight\0");
      *m.view = static_cast<WalkView>(view);
      if (!m.viewNote.empty()) ImGui::TextWrapped("%s", m.viewNote.c_str());
      ImGui::Checkbox("gaze cursor", m.showGaze);
      ImGui::Text("camera: %s", m.camera.c_str());
      if (ImGui::Button("screenshot (P)")) m.screenshotRequested = true;
    }
    openAll_.reset();
    allOpen_ = everyOpen_;
    ImGui::Separator();
    if (m.completedAtSec >= 0.0)
      ImGui::Text("All %zu candles lit in %.1f s!", m.candles, m.completedAtSec);
    else
      ImGui::Text("Candles lit: %zu / %zu", m.candlesLit, m.candles);
    ImGui::TextDisabled("F1 all sections  Tab hide  H help");
    ImGui::PopItemWidth();
    recordWindow(drawn_, "fovea-walk");
    ImGui::End();
  }
  if (help_) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::Begin("help", &help_, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(kWalkHelp);
    recordWindow(drawn_, "help");
    ImGui::End();
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace fovea::game
