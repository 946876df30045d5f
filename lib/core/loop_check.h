#pragma once
// Brent's check for an iteration whose next state is a function of its
// current state alone (a walk over triangles, the rounds that shrink a
// cavity): once a state comes back, the iteration goes round the same loop
// for ever, so whatever it would do at its step limit it can do now. The
// state at each power-of-two step is kept and every later step compared
// with it: a loop of length L entered by step m is found by step
// 2 max(m, L) + L or so, and no step is reported before a state repeats.

#include <cstdint>
#include <tuple>

namespace pam {

template <class... Parts>
class LoopCheck {
 public:
  // One step, the iteration in the state made of these parts: true when an
  // earlier step was in the same state (never otherwise).
  bool repeats(const Parts&... parts) {
    const bool keep = step_ == next_keep_;
    ++step_;
    if (keep) {
      kept_ = std::tie(parts...);  // copy-assigns into the parts kept: no allocation once warm
      kept_any_ = true;
      next_keep_ *= 2;
      return false;
    }
    return kept_any_ && kept_ == std::tie(parts...);
  }

  // For a new iteration (what was kept is forgotten, its storage kept).
  void restart() {
    step_ = 0;
    next_keep_ = 1;
    kept_any_ = false;
  }

 private:
  std::tuple<Parts...> kept_{};
  bool kept_any_ = false;
  std::int64_t step_ = 0, next_keep_ = 1;
};

}  // namespace pam
