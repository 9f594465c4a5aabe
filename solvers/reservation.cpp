#include "mrmp/solvers/reservation.hpp"

namespace mrmp {
namespace {

void emit(const std::vector<Place>& places, bool motion, bool permanent, Timestep t,
          std::vector<Reservation>& out) {
  for (const Place& q : places) {
    if (q.atVertex()) {
      out.push_back(Reservation{motion ? Reservation::Kind::Wait : Reservation::Kind::Vertex,
                                permanent, q.vertex, t});
    } else {
      // Inside an edge `step` timesteps after entering it: forbid entering it then.
      out.push_back(Reservation{Reservation::Kind::Edge, permanent, q.edge, t - q.step});
    }
  }
}

}  // namespace

void reservationsFor(const ConflictChecker& conflicts, AgentId self, AgentId other,
                     const Roadmap& other_roadmap, const Path& path,
                     std::vector<Reservation>& out) {
  if (path.empty()) return;
  PathCursor cursor(other_roadmap, path);
  std::vector<Place> places;
  const Timestep end = endTime(path);
  for (Timestep t = 0; t < end; ++t) {
    places.clear();
    conflicts.conflictingStates(other, cursor.stateAt(t), self, places);
    emit(places, false, false, t, out);
    places.clear();
    conflicts.conflictingMotions(other, cursor.motionAt(t), self, places);
    emit(places, true, false, t, out);
  }
  restingReservations(conflicts, self, other, path.back().vertex, end, out);
}

void restingReservations(const ConflictChecker& conflicts, AgentId self, AgentId other, VertexId at,
                         Timestep from, std::vector<Reservation>& out) {
  const Place rest = vertexPlace(at);
  std::vector<Place> places;
  conflicts.conflictingStates(other, rest, self, places);
  emit(places, false, true, from, out);
  places.clear();
  conflicts.conflictingMotions(other, rest, self, places);
  emit(places, true, true, from, out);
}

void momentReservations(const ConflictChecker& conflicts, AgentId self, AgentId other,
                        const Place& state, Timestep t, const Place* motion,
                        std::vector<Reservation>& out) {
  std::vector<Place> places;
  conflicts.conflictingStates(other, state, self, places);
  emit(places, false, false, t, out);
  if (motion == nullptr) return;
  places.clear();
  conflicts.conflictingMotions(other, *motion, self, places);
  emit(places, true, false, t, out);
}

void addReservations(const std::vector<Reservation>& reservations, ConstraintTable& table,
                     Timestep shift) {
  for (const Reservation& r : reservations) {
    const Timestep t = r.t + shift;
    switch (r.kind) {
      case Reservation::Kind::Vertex:
        r.permanent ? table.forbidVertexFrom(r.id, t) : table.forbidVertex(r.id, t);
        break;
      case Reservation::Kind::Edge:
        r.permanent ? table.forbidEdgeFrom(r.id, t) : table.forbidEdge(r.id, t);
        break;
      case Reservation::Kind::Wait:
        r.permanent ? table.forbidWaitFrom(r.id, t) : table.forbidWait(r.id, t);
        break;
    }
  }
}

}  // namespace mrmp
