// The window's state for ImGui's frame without asking the X server each frame. Dear ImGui 1.86's
// GLFW backend (ImGui_ImplGlfw_NewFrame) polls the window size twice, the focus and the cursor
// position: four round trips to the X server per frame, each waiting behind the previous frame's
// image on a software display (Xvfb) — 5-11 ms of the studio's slowest UI frames. Here they are
// kept from GLFW's callbacks, installed before the backend's (which it chains to); the backend
// still handles keys, text, buttons and the wheel.
#include <cfloat>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "studio_app.h"

namespace sf::studio_app {

namespace {

struct Platform {
  int winW = 0, winH = 0, fbW = 0, fbH = 0;
  bool focused = true, inside = false;
  double mouseX = 0, mouseY = 0;
  bool justPressed[ImGuiMouseButton_COUNT] = {};
  double time = 0;
  GLFWcursor* cursors[ImGuiMouseCursor_COUNT] = {};
  ImGuiMouseCursor shownCursor = ImGuiMouseCursor_COUNT;  // none set yet
  bool cursorHidden = false;
};
Platform gPlatform;

}  // namespace

void installPlatformCallbacks(GLFWwindow* w) {
  Platform& p = gPlatform;
  glfwGetWindowSize(w, &p.winW, &p.winH);
  glfwGetFramebufferSize(w, &p.fbW, &p.fbH);
  p.focused = glfwGetWindowAttrib(w, GLFW_FOCUSED) != 0;
  p.inside = glfwGetWindowAttrib(w, GLFW_HOVERED) != 0;
  glfwGetCursorPos(w, &p.mouseX, &p.mouseY);
  glfwSetWindowSizeCallback(w, [](GLFWwindow*, int width, int height) {
    gPlatform.winW = width;
    gPlatform.winH = height;
  });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow*, int width, int height) {
    gPlatform.fbW = width;
    gPlatform.fbH = height;
  });
  glfwSetWindowFocusCallback(w, [](GLFWwindow*, int focused) { gPlatform.focused = focused != 0; });
  glfwSetCursorEnterCallback(w, [](GLFWwindow*, int entered) { gPlatform.inside = entered != 0; });
  glfwSetCursorPosCallback(w, [](GLFWwindow*, double x, double y) {
    gPlatform.mouseX = x;
    gPlatform.mouseY = y;
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow*, int button, int action, int) {
    if (action == GLFW_PRESS && button >= 0 && button < ImGuiMouseButton_COUNT) gPlatform.justPressed[button] = true;
  });
  // The backend's cursors, made here too (its own are private to it).
  p.cursors[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
  p.cursors[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
  p.cursors[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
  p.cursors[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
  p.cursors[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
}

void framebufferSize(int& width, int& height) {
  width = gPlatform.fbW;
  height = gPlatform.fbH;
}

void platformNewFrame(GLFWwindow* w) {
  Platform& p = gPlatform;
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(p.winW), static_cast<float>(p.winH));
  if (p.winW > 0 && p.winH > 0)
    io.DisplayFramebufferScale = ImVec2(static_cast<float>(p.fbW) / static_cast<float>(p.winW),
                                        static_cast<float>(p.fbH) / static_cast<float>(p.winH));
  const double now = glfwGetTime();
  io.DeltaTime = p.time > 0 ? static_cast<float>(now - p.time) : 1.f / 60.f;
  if (io.DeltaTime <= 0) io.DeltaTime = 1e-6f;
  p.time = now;
  // A press shorter than a frame still counts as held for one frame (as the backend does); the
  // buttons' state is GLFW's own, kept from its events.
  for (int i = 0; i < ImGuiMouseButton_COUNT; ++i) {
    io.MouseDown[i] = p.justPressed[i] || glfwGetMouseButton(w, i) == GLFW_PRESS;
    p.justPressed[i] = false;
  }
  io.MousePos = p.inside || p.focused ? ImVec2(static_cast<float>(p.mouseX), static_cast<float>(p.mouseY))
                                      : ImVec2(-FLT_MAX, -FLT_MAX);
  // The cursor's shape, changed only when ImGui asks for another.
  if (!(io.ConfigFlags & ImGuiConfigFlags_NoMouseCursorChange)) {
    const ImGuiMouseCursor c = ImGui::GetMouseCursor();
    const bool hide = c == ImGuiMouseCursor_None || io.MouseDrawCursor;
    if (hide != p.cursorHidden) {
      glfwSetInputMode(w, GLFW_CURSOR, hide ? GLFW_CURSOR_HIDDEN : GLFW_CURSOR_NORMAL);
      p.cursorHidden = hide;
    }
    if (!hide && c != p.shownCursor) {
      glfwSetCursor(w, p.cursors[c] ? p.cursors[c] : p.cursors[ImGuiMouseCursor_Arrow]);
      p.shownCursor = c;
    }
  }
}

void releasePlatformCursors() {
  for (GLFWcursor*& c : gPlatform.cursors) {
    if (c) glfwDestroyCursor(c);
    c = nullptr;
  }
}

}  // namespace sf::studio_app
