#pragma once
// The player script of the animation page (viz/animation.js, compiled in by viz/CMakeLists.txt).

namespace mrmp::viz::detail {

/// The text of viz/animation.js.
const char* animationScript() noexcept;

}  // namespace mrmp::viz::detail
