#pragma once
//! \file Undo and redo over a tool's whole state (the palette and pattern tools): each change
//! records the state before it; undo and redo swap the current state with the other stack's top.

#include <utility>
#include <vector>

namespace depict::studio {

template <class State>
class History {
  public:
    //! \brief A change is made: `before` is what undo returns to; redo is forgotten.
    void record(State before) {
        undo_.push_back(std::move(before));
        redo_.clear();
    }
    //! \brief `current` becomes the state before the last change; false when there is none.
    bool undo(State& current) { return step(undo_, redo_, current); }
    bool redo(State& current) { return step(redo_, undo_, current); }
    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }

  private:
    static bool step(std::vector<State>& from, std::vector<State>& to, State& current) {
        if (from.empty()) return false;
        to.push_back(std::move(current));
        current = std::move(from.back());
        from.pop_back();
        return true;
    }
    std::vector<State> undo_, redo_;
};

}  // namespace depict::studio
