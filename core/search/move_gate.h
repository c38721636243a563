#pragma once
// One move per click in the human study: a click is accepted only when no move is in flight
// and at least `interval` seconds have passed since the last accepted one (a double click's
// second click, ~100 ms later, is dropped rather than walking there and back).
namespace proreff {

class MoveGate {
  public:
    /// `interval` in seconds; default 0.35.
    explicit MoveGate(double interval = 0.35) : interval_(interval) {}

    /// True (and the click counts as the last accepted one) when the click at `now` seconds
    /// (any monotonic clock) may move; false while busy or within the interval.
    bool accept(double now, bool busy) {
        if (busy || (accepted_ && now - last_ < interval_)) return false;
        accepted_ = true;
        last_ = now;
        return true;
    }

  private:
    double interval_;
    double last_ = 0;
    bool accepted_ = false;
};

}  // namespace proreff
