// The host side of one contact interface (design §2 "the host owns all
// per-point state", §5; issue 4).
//
// One contact point per slave node. ContactInterface holds what every
// interface has: the slave and master nodes with their positions, the
// per-point state (pairing and law state, double-buffered with the step),
// the penalties, and the point blocks. Two kinds derive from it, each with
// the topology of its own sides:
//   SurfaceInterface   two side sets: master facets and the spatial search
//                      (ntn, nts, ...);
//   EmbeddedInterface  a root body inside a soil block: the soil cell of
//                      each root node, the root's tangents and the soil
//                      stress there (line_element).
// create() picks the kind from the spec. Each Newton iteration evaluate():
//   1. takes the current and start-of-step positions from the displacement,
//   2. re-pairs the points this rank owns (the scheme decides how, with its
//      own hysteresis; schemes with a fixed pairing pair once),
//   3. evaluates every owned point: scheme kinematics q = (g_N, dg_T), law
//      response lambda = (-p_N, t_T), and the point's residual and tangent
//        r = A J^T lambda,   K = A (J^T D J + sum_k lambda_k H_k)
//      (ContactScheme.h), kept in a buffer,
//   4. adds the buffered blocks to the linear system (add_to).
// Steps 2 and 3 run on the assembly's thread team (solver.threads): each
// member takes a contiguous range of the owned points, in order, with its own
// kinematics scratch and block buffer, and add_to() adds the members' blocks
// in member order, which is the order of the points. So the system and every
// point's state are the same bit for bit for any number of threads. The
// scheme's pair() and kinematics() and the law's update() are therefore
// called concurrently for different points (ContactScheme.h, InterfaceLaw.h);
// a law's external variables are evaluated on the calling thread first.
// A point is assembled by the rank that owns its slave node. Positions are
// computed from the replicated displacement vector, so every rank sees the
// whole master side without communication (the documented limit: O(surface)
// memory per rank, docs/architecture.md).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rhizo/common/Archive.h"
#include "rhizo/model/Model.h"
#include "rhizo/sdk/ContactScheme.h"
#include "rhizo/sdk/InterfaceLaw.h"
#include "rhizo/sdk/Parameters.h"
#include "rhizo/sdk/Status.h"

namespace rhizo {

class LinearSystem;
class ThreadTeam;

/// Result of one contact point at the trial state (outputs, history).
struct ContactPointResult {
  double gap = 0.0;             ///< g_N [m]
  double pressure = 0.0;        ///< p_N [Pa]
  Vec2 traction = Vec2::Zero();  ///< t_T in the local frame [Pa]
  Vec3 traction_vector = Vec3::Zero();  ///< sum_a t_T,a tau_a (global frame) [Pa]
  Vec3 normal = Vec3::Zero();
  double slip = 0.0;            ///< accumulated tangential slip path sum |dg_T| [m]
  double area = 0.0;            ///< [m2]
  ContactStatus status = ContactStatus::open;
  int facet = -1;               ///< master facet of the pairing, -1 unpaired
  double explicit_error = 0.0;  ///< InterfaceResponse::explicit_error [Pa]
};

class ContactInterface {
public:
  /// The interface model.interfaces[index], of the kind its spec names
  /// (embedded or two side sets). `node_owner` is the partition's owner rank
  /// of every mesh node; this rank owns the points of its slave nodes.
  static std::unique_ptr<ContactInterface> create(const Model& model, int index, std::span<const int> node_owner,
                                                  int rank);

  /// The scheme's input-time check (ContactScheme::check) of
  /// model.interfaces[index] in the reference configuration: builds the
  /// topology only (no penalties, no state). Empty if it passes.
  static std::string check_scheme(const Model& model, int index);

  /// The keys that the host reads from every `interfaces.*.scheme` map,
  /// besides the scheme plugin's own parameters (InterfaceSpec): the one
  /// declaration that the case reader validates against and that
  /// `rhizo describe` prints with every contact scheme.
  static const ParameterSchema& scheme_host_schema();

  virtual ~ContactInterface() = default;
  ContactInterface(const ContactInterface&) = delete;
  ContactInterface& operator=(const ContactInterface&) = delete;

  const InterfaceSpec& spec() const { return model_.interfaces[static_cast<std::size_t>(index_)]; }
  int n_points() const { return static_cast<int>(slave_nodes_.size()); }
  double normal_penalty() const { return eps_N_; }
  double tangential_penalty() const { return eps_T_; }
  double search_radius() const { return radius_; }

  /// Steps 1-3 above at displacement u (start of step: u_old), the points
  /// shared out over `team`. Returns the worst law status of the owned
  /// points; `pairing_changes` receives the number of owned points whose
  /// master facet changed in this call.
  Status evaluate(std::span<const double> u, std::span<const double> u_old, bool update_pairing, bool force_stick,
                  double time, double dt, ThreadTeam& team, int& pairing_changes);
  /// True if an evaluated point couples DOFs that its registered sparsity
  /// pattern lacks; grow_patterns() then widens them (the caller rebuilds the
  /// linear system, collectively).
  bool needs_new_pattern() const { return needs_pattern_; }
  /// The first exception the scheme or the law threw in the last evaluate()
  /// (the point then counts as not_converged, so the step cuts back); empty if none.
  const std::string& plugin_error() const { return plugin_error_; }
  void grow_patterns();
  /// Appends the DOF lists of the registered patterns (for the graph).
  void append_patterns(std::vector<std::vector<long long>>& element_dofs) const;
  /// Step 4: adds the buffered point blocks to the system.
  void add_to(LinearSystem& system) const;

  void commit();
  void restore();
  /// The converged state (checkpoint, issue 14): pairings, law states, slip
  /// paths, tangents and the sparsity patterns. load() throws
  /// CheckpointError when the archive does not fit this interface.
  void save(ArchiveWriter& ar) const;
  void load(ArchiveReader& ar);

  /// Trial results of the owned points (others are default: open, zero).
  const std::vector<ContactPointResult>& results() const { return results_; }
  const std::vector<int>& slave_nodes() const { return slave_nodes_; }
  bool owns(int point) const { return owned_[static_cast<std::size_t>(point)] != 0; }

protected:
  /// Mean reference element sizes of the two sides and the largest one: the
  /// `auto` penalties and search radius.
  struct ElementSizes {
    double slave = 0.0, master = 0.0, largest = 0.0;
  };

  /// How many rings of master facets around its current master nodes a
  /// point's sparsity pattern holds ahead of sliding (grow_patterns()).
  static constexpr int kPatternRings = 2;

  ContactInterface(const Model& model, int index) : model_(model), index_(index), dim_(model.dim()) {}

  /// Once the derived class has built its topology: the points this rank
  /// owns, the search radius, the penalties and the per-point state.
  void initialise(std::span<const int> node_owner, int rank, const ElementSizes& h);
  /// Reference (and initial current) positions of the slave and master nodes.
  void set_reference_positions();
  /// The fields every interface fills in ContactSurfaces.
  ContactSurfaces common_surfaces() const;

  /// Both sides for the scheme, in the current configuration.
  virtual ContactSurfaces surfaces() const = 0;
  /// Before a pairing sweep (the spatial search of the master facets).
  virtual void prepare_pairing(const ContactSurfaces& surfaces) { (void)surfaces; }
  /// A law's external variable at point p (reference position, time).
  virtual double external_at(const ScalarField& field, std::size_t p, double time) const = 0;
  /// Adds to `nodes` (global ids) the master nodes within kPatternRings of
  /// the master nodes `master` (interface indices); nothing by default.
  virtual void add_pattern_neighbours(std::span<const int> master, std::vector<int>& nodes) const {
    (void)master;
    (void)nodes;
  }
  /// An upper bound of the facet (or cell) index a pairing may name: a
  /// restarted pairing is checked against it.
  virtual std::size_t pairing_bound() const = 0;

  const Model& model_;
  int index_ = -1;
  int dim_ = 2;
  // The sides (local to the interface): global node ids, reference
  // tributary areas and normals, reference and current positions.
  std::vector<int> slave_nodes_, master_nodes_;
  std::vector<double> slave_area_;
  std::vector<Vec3> slave_normal_, slave_X_, master_X_;
  std::vector<Vec3> slave_x_, slave_x_old_, master_x_, master_x_old_;
  double eps_N_ = 0.0, eps_T_ = 0.0, radius_ = 0.0;

private:
  struct Block {
    int n = 0;            ///< DOFs
    std::size_t offset = 0;  ///< into dofs_ / rhs_; the matrix at k_offset
    std::size_t k_offset = 0;
  };
  /// What one evaluate() passes to each point.
  struct Sweep {
    const ContactSurfaces& surfaces;
    bool force_stick;
    double time, dt;
    std::string scheme_who, law_who;  ///< names for plugin_error_
  };
  /// The scratch and the output of one member of the thread team, for the
  /// contiguous range of owned points it evaluates (in order).
  struct Workspace {
    ContactKinematics kin;
    std::vector<Block> blocks;
    std::vector<long long> block_dofs;
    std::vector<double> block_k, block_r;
    std::string error;        ///< the first exception of its points
    int worst = 0;            ///< the worst status of its points
    int pairing_changes = 0;
    bool needs_pattern = false;
  };

  void update_positions(std::span<const double> u, std::span<const double> u_old);
  /// Step 2 at one owned point (with the ping-pong guard).
  void pair_point(const Sweep& sweep, int p, Workspace& ws);
  /// Step 3 at one owned point; its status.
  Status evaluate_point(const Sweep& sweep, int p, Workspace& ws);
  /// Buffers point p's block from the law response r (ws.kin holds its kinematics).
  void buffer_block(std::size_t p, const InterfaceResponse& r, bool law_active, Workspace& ws);
  /// Folds the members' errors (the first in point order) and statuses into
  /// plugin_error_ and the returned status, and clears them.
  int collect_status();

  std::vector<char> owned_;
  std::vector<int> owned_points_;
  bool paired_once_ = false;
  // Per-point state, double-buffered.
  std::vector<ContactPairing> pairing_old_, pairing_;
  /// Ping-pong guard (pair_point()): per point, the facet its pairing
  /// last left (-2: none) and how often it returned there within the increment.
  static constexpr int kMaxReturns = 2;
  std::vector<int> left_facet_, ping_pong_;
  int law_state_size_ = 0;
  std::vector<double> law_old_, law_new_;
  std::vector<double> slip_old_;  ///< accumulated slip path at the start of the step
  std::vector<ContactPointResult> results_;
  std::vector<Vec3> tangent_;     ///< trial first tangent (becomes the reference tangent on commit)
  // Sparsity patterns (global node ids, sorted) and the buffered blocks.
  std::vector<std::vector<int>> pattern_;
  std::string plugin_error_;
  bool needs_pattern_ = false;
  std::vector<std::vector<int>> current_nodes_;  ///< per owned point, this evaluation (sorted)
  std::vector<std::vector<int>> current_master_;  ///< the master nodes among them, as master-side indices
  /// One per member of the last evaluate()'s team; their blocks, in member
  /// order, are the owned points' blocks in point order (add_to()).
  std::vector<Workspace> work_;
  // External variables of the law (e.g. suction), from Model::fields, in
  // the order of the law's external_variables(); evaluated at each owned
  // point (external_at, end-of-step time) into external_, point-major, on
  // the calling thread (a field's Expression is not re-entrant).
  std::vector<std::shared_ptr<const ScalarField>> external_fields_;
  std::vector<double> external_;
};

}  // namespace rhizo
