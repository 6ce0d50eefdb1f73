// grip's scene schema: every key, its type, range, default, unit and doc string. The unmarked
// keys are the stable vocabulary; keys marked "(grip)" are additions documented here.
#include "input/schema.hpp"
#include "output/frame_fields.hpp"

namespace grip {

namespace {

SchemaNode amplitude_schema() {
  SchemaNode a = map_node(
      "Time history multiplying the value: `constant` (1), `ramp` (linear from 0 at `start` to "
      "1 at `end`), `smooth_step` (10s^3 - 15s^4 + 6s^5 with s = (t - start)/(end - start), "
      "zero velocity and acceleration at both ends, as Abaqus' SMOOTH STEP), `sine` "
      "(sin(2 pi frequency (t - start)) from `start` on, 0 before), `table` (piecewise linear "
      "through the points (times[i], values[i]), held at the first value before the first time "
      "and at the last after the last, as Abaqus' tabular amplitude).");
  a.add("type", enum_node("Amplitude shape.", {"constant", "ramp", "smooth_step", "sine", "table"},
                          "constant"));
  a.add("start", real_node("Time at which the ramp starts.", 0.0).non_negative().units("s"));
  a.add("end", real_node("Time at which the ramp reaches 1 (must be > start).", 0.0)
                   .non_negative()
                   .units("s"));
  a.add("frequency",
        real_node("(grip) sine: frequency (must be > 0).", 0.0).non_negative().units("Hz"));
  a.add("times", real_list_node("table: the times of the points, increasing.").units("s"));
  a.add("values", real_list_node("table: the amplitude at each of `times` (same length)."));
  return a;
}

SchemaNode tire_schema() {
  SchemaNode t = map_node(
      "(grip) tire: the cross-section (a carcass strip of constant thickness from bead to bead, "
      "the tread on the flat crown) revolved about the spin axis, parallel to y through "
      "`center`; x forward, z up, the tread touching z = 0 at x = 0 with the default centre. "
      "Defaults: a 225/45R17 tire on an 8 in rim, 11,520 elements (docs/tire.md).");
  t.add("outer_radius",
        real_node("Radius of the tread's outer surface.", 0.317).range(0.05, 2.0).units("m"));
  t.add("rim_diameter", real_node("Rim diameter: the bead faces lie at half of it (17 in).", 0.4318)
                            .range(0.05, 4.0)
                            .units("m"));
  t.add("rim_width",
        real_node("Width between the carcass's outer faces at the beads (8 in).", 0.203)
            .range(0.01, 1.0)
            .units("m"));
  t.add("section_width",
        real_node("Width between the carcass's outer faces at the widest point.", 0.225)
            .range(0.01, 1.0)
            .units("m"));
  t.add("tread_width",
        real_node("Width of the tread (the flat crown).", 0.18).range(0.01, 1.0).units("m"));
  t.add("tread_depth",
        real_node("Depth of the pattern layer (the grooves).", 0.008).positive().units("m"));
  t.add("tread_base", real_node("Thickness of the uncut tread layer under the grooves.", 0.0015)
                          .positive()
                          .units("m"));
  t.add("carcass_thickness",
        real_node("Thickness of the carcass strip (sidewalls and crown).", 0.009)
            .positive()
            .units("m"));
  t.add("widest_height",
        real_node("Height of the widest point above the rim radius, as a fraction of the height "
                  "of the carcass mid-line at the crown above it.",
                  0.5)
            .range(0.1, 0.9));
  t.add("center", real_list_node("A point of the spin axis (default [0, 0, outer_radius]).")
                      .size(3)
                      .units("m"));
  t.add("cells_around", int_node("Sectors all round (uniform).", 160).range(8, 100000));
  t.add("cells_across", int_node("Cells across the tread width.", 12).range(1, 10000));
  t.add("cells_depth",
        int_node("Cells through the tread depth (pattern layer).", 2).range(1, 1000));
  t.add("cells_base", int_node("Cells through the tread base.", 1).range(1, 1000));
  t.add("cells_carcass", int_node("Cells through the carcass thickness (`ply` lies on the "
                                  "node layer cells_carcass / 2, rounded down).",
                                  2)
                             .range(2, 1000));
  t.add("cells_sidewall",
        int_node("Cells along each sidewall, from the tread edge to the bead.", 3).range(2, 10000));
  t.add("cells_apex",
        int_node("Carcass cells along each sidewall, counted from the bead, in the element set "
                 "`bead_apex` (the bead region: the hard apex filler, the ply turn-up and the "
                 "chafer of a real tire's lower sidewall, to be given a material of its own); "
                 "the other carcass cells form `carcass_body`, and `carcass` keeps all. 0: "
                 "neither set. At most cells_sidewall - 1.",
                 0)
            .range(0, 10000));
  return t;
}

SchemaNode tire_pattern_schema() {
  SchemaNode p = map_node(
      "(grip) tire: the tread pattern, whole cells of the pattern layer removed (the base is "
      "never cut).");
  p.add("type", enum_node("`smooth`: none; `ribs`: circumferential grooves; `blocks`: ribs cut "
                          "by lateral grooves at the pitch; `lugs`: V-shaped lateral grooves at "
                          "lug_angle from each shoulder to the centre rib.",
                          {"smooth", "ribs", "blocks", "lugs"}, "smooth"));
  p.add("grooves", int_node("ribs, blocks: circumferential grooves (evenly spaced, ribs between "
                            "and at the shoulders).",
                            4)
                       .range(0, 1000));
  p.add("groove_width",
        int_node("ribs, blocks: cells across per circumferential groove.", 1).range(1, 1000));
  p.add("pitches", int_node("blocks, lugs: lateral grooves around (must divide cells_around).", 40)
                       .range(1, 100000));
  p.add("lateral_groove_width",
        int_node("blocks, lugs: cells around per lateral groove (less than the pitch).", 1)
            .range(1, 100000));
  p.add("lug_angle",
        real_node("lugs: angle of the lateral grooves to the axis (a staircase of cells; its "
                  "step between neighbouring cells across must be less than "
                  "lateral_groove_width).",
                  30.0)
            .range(0.0, 80.0)
            .units("deg"));
  return p;
}

SchemaNode mesh_schema() {
  SchemaNode m = map_node("The hex8 mesh: a built-in generator or a Gmsh file.");
  m.add("generator", enum_node("`box`: rectangular block; `tapered_block`: block whose top face is "
                               "`top_size`; `gmsh`: read `file` (.msh 4.1, hexahedra); `tire`: "
                               "a tire revolved about the y axis from `tire`, with the tread "
                               "`pattern` (docs/tire.md).",
                               {"box", "tapered_block", "gmsh", "tire"}, "box"));
  m.add("size", real_list_node("Block size x, y, z; the bottom face is z = 0, x and y are "
                               "centred on 0 (box, tapered_block: bottom face size).",
                               std::vector<double>{0.02, 0.02, 0.01})
                    .positive()
                    .size(3)
                    .units("m"));
  m.add("cells", int_list_node("Number of cells in x, y, z.", std::vector<long long>{8, 8, 4})
                     .range(1, 1e7)
                     .size(3));
  m.add("top_size",
        real_list_node("tapered_block: size x, y of the top face.").positive().size(2).units("m"));
  m.add("z_grading",
        real_node("(grip) Ratio of the top cell height to the bottom cell height; > 1 refines "
                  "towards the bottom (contact) face, geometric progression.",
                  1.0)
            .range(1e-3, 1e3));
  m.add("x_grading", real_node("(grip) Ratio of the xmax cell width to the xmin one; > 1 refines "
                               "towards xmin (e.g. a symmetry plane), geometric progression.",
                               1.0)
                         .range(1e-3, 1e3));
  m.add(
      "y_grading",
      real_node("(grip) As x_grading, along y (> 1 refines towards ymin).", 1.0).range(1e-3, 1e3));
  m.add("file", string_node("gmsh: path of the .msh 4.1 file, relative to the scene file."));
  m.add("tire", tire_schema());
  m.add("pattern", tire_pattern_schema());
  return m;
}

SchemaNode material_schema() {
  SchemaNode m = map_node(
      "The rubber. `linear_elastic` (E, nu; small-strain, for verification), `neo_hookean` "
      "(W = C10 (I1bar - 3) + K/2 (J - 1)^2), `mooney_rivlin` (adds C01 (I2bar - 3)).");
  m.add("model", enum_node("Material model.", {"linear_elastic", "neo_hookean", "mooney_rivlin"},
                           "neo_hookean"));
  m.add("density", real_node("Mass density.", 1100.0).positive().units("kg/m^3"));
  m.add("E", real_node("linear_elastic: Young's modulus.").positive().units("Pa"));
  m.add("nu", real_node("linear_elastic: Poisson's ratio.").range(-1.0, 0.5, true, true));
  m.add("C10",
        real_node("neo_hookean, mooney_rivlin: C10 (initial shear modulus 2(C10 + C01)).", 0.5e6)
            .positive()
            .units("Pa"));
  m.add("C01", real_node("mooney_rivlin: C01.", 0.0).non_negative().units("Pa"));
  m.add("bulk_modulus",
        real_node("neo_hookean, mooney_rivlin: bulk modulus K.", 50.0e6).positive().units("Pa"));
  SchemaNode v = map_node(
      "(grip) neo_hookean, mooney_rivlin: Prony-series viscoelasticity of the isochoric stress, "
      "as Abaqus' *VISCOELASTIC, TIME=PRONY. C10, C01 are then the instantaneous moduli; the "
      "relaxation modulus is G(t) = G0 (1 - sum g_i (1 - exp(-t/tau_i))), the long-term one "
      "G0 (1 - sum g_i). The volumetric response stays elastic. Absent: elastic. Not with "
      "linear_elastic (an input error). docs/theory.md section 2b.");
  v.add("g", real_list_node("Relative shear moduli g_i >= 0, sum < 1, at most 8 terms.")
                 .range(0.0, 1.0, false, true));
  v.add("tau", real_list_node("Relaxation times tau_i, one per g_i.").positive().units("s"));
  m.add("viscoelastic", v.if_given());
  return m;
}

SchemaNode element_schema() {
  SchemaNode e = map_node("Hex8 formulation, hourglass control and bulk viscosity.");
  e.add(
      "formulation",
      enum_node("`reduced`: 1-point with Flanagan-Belytschko hourglass control (C3D8R); "
                "`full`: 2x2x2 Gauss; `fbar`: 2x2x2 with F-bar (near-incompressible rubber); "
                "`assumed_strain`: 1-point with co-rotational assumed-strain stabilisation from "
                "the material's current moduli (Belytschko-Bindeman ASQBI; no coefficient; "
                "about 1.7 times reduced's cost; for sliding blocks on coarse meshes it "
                "matches fbar, see docs/formulations.md); `one_point_fbar`: the same 1-point "
                "element with the hourglass energy of the mean-dilatation element (fbar's "
                "stiffness on parallelepipeds at assumed_strain's cost; stiffer than "
                "assumed_strain in bending, softer in confined compression: docs/theory.md "
                "section 3; it meets the coarse-mesh accuracy targets of "
                "docs/verification.md; the default: within 2 % of the converged stiffness on "
                "a 4 x 4 x 4 bonded block, at 1.6 times reduced's cost, docs/performance.md; "
                "like fbar it is too stiff in bending of elements much longer than thick).",
                {"reduced", "full", "fbar", "assumed_strain", "one_point_fbar"}, "one_point_fbar"));
  e.add("hourglass_stiffness",
        real_node("reduced: Flanagan-Belytschko stiffness coefficient (as LS-DYNA's QM for "
                  "IHQ=4; 0.03-0.1 usual).",
                  0.03)
            .range(0.0, 1.0));
  e.add("bulk_viscosity_linear",
        real_node("(grip) Linear bulk viscosity b1 (Abaqus default 0.06).", 0.06).range(0, 10));
  e.add("bulk_viscosity_quadratic",
        real_node("(grip) Quadratic bulk viscosity b2 (Abaqus default 1.2).", 1.2).range(0, 10));
  return e;
}

SchemaNode part_schema() {
  SchemaNode p = map_node(
      "A part: an element set of the mesh with its material and element formulation. Nodes "
      "shared by parts get mass and force from each.");
  p.add("elements",
        string_node("Element set (generators: `all`; Gmsh: the physical volumes by name).").must());
  p.add("material", string_node("Material: a name of scene.materials.").must());
  for (const auto& [key, child] : element_schema().children) p.add(key, child);
  return p;
}

SchemaNode constraint_schema() {
  SchemaNode c = map_node(
      "A prescribed motion of a node set. `displacement`/`velocity`: one component (or `all`) "
      "follows value * amplitude(t). `rigid_plate`: all nodes move as one translating body "
      "under `force` * amplitude(t), with the `fixed` components held at zero velocity; its "
      "reaction is reported.");
  c.add("nodes",
        string_node("Node set (generators: bottom top xmin xmax ymin ymax sides).").must());
  c.add("type",
        enum_node("Kind of constraint.", {"displacement", "velocity", "rigid_plate"}).must());
  c.add("component", enum_node("displacement, velocity: component.", {"x", "y", "z", "all"}));
  c.add("value", real_node("displacement (m) or velocity (m/s) value times the amplitude.", 0.0));
  c.add("force", real_list_node("rigid_plate: applied force times the amplitude.",
                                std::vector<double>{0.0, 0.0, 0.0})
                     .size(3)
                     .units("N"));
  c.add("fixed", string_list_node("rigid_plate: components held at zero velocity.",
                                  std::vector<std::string>{})
                     .size(-1));
  c.children.back().second.choices = {"x", "y", "z"};
  c.add("mass", real_node("(grip) rigid_plate: mass added to the plate's nodes.", 0.0)
                    .non_negative()
                    .units("kg"));
  c.add("amplitude", amplitude_schema());
  return c;
}

SchemaNode rigid_body_schema() {
  SchemaNode b = map_node(
      "A node set moving as one rigid body (a rim: the tire's bead) that translates and spins "
      "about one axis of fixed direction through its centre. Translations: free under `force` * "
      "amplitude(t), or `fixed` at zero velocity. Spin: `prescribed` (angular_velocity * "
      "spin.amplitude(t)) or `free` (its nodes' inertia about the axis plus `spin.inertia`, "
      "under their forces' moment and `spin.torque`). History: reaction and moment about the "
      "centre (what holds and drives the body), the centre's displacement, spin rate and "
      "angle.");
  b.add("nodes", string_node("Node set of the body.").must());
  b.add("axis", real_list_node("Spin axis direction (normalised on input; right-handed spin).",
                               std::vector<double>{0.0, 1.0, 0.0})
                    .size(3));
  b.add("center", real_list_node("A point of the spin axis; default the nodes' centre of mass "
                                 "(a body with free translations must turn about it).")
                      .size(3)
                      .units("m"));
  b.add("force", real_list_node("Applied force on the body times the amplitude.",
                                std::vector<double>{0.0, 0.0, 0.0})
                     .size(3)
                     .units("N"));
  b.add("fixed", string_list_node("Translation components held at zero velocity.",
                                  std::vector<std::string>{})
                     .size(-1));
  b.children.back().second.choices = {"x", "y", "z"};
  b.add("mass", real_node("Mass added to the body's nodes' mass (a rim, a hub).", 0.0)
                    .non_negative()
                    .units("kg"));
  b.add("damping",
        real_node("(grip) A viscous damper on the free translations, force -damping * V (the "
                  "damper of a suspension, to settle the bounce of a tire loaded by force "
                  "control; no force at rest). Its dissipation is negative external work of "
                  "the body's reaction.",
                  0.0)
            .non_negative()
            .units("N s/m"));
  b.add("amplitude", amplitude_schema());
  SchemaNode sp = map_node("The spin about the axis.");
  sp.add("type", enum_node("`prescribed`: the spin rate follows angular_velocity * amplitude(t); "
                           "`free`: from the body's equation of motion about the axis.",
                           {"prescribed", "free"}, "prescribed"));
  sp.add("angular_velocity",
         real_node("prescribed: spin rate times the amplitude.", 0.0).units("rad/s"));
  sp.add(
      "inertia",
      real_node(
          "Rotational inertia about the axis added to the nodes' own (a wheel): free, in the "
          "equation of motion; prescribed, in the kinetic energy and the reaction moment (so that "
          "a restart may switch a free spin to a prescribed one without changing the energy).",
          0.0)
          .non_negative()
          .units("kg m^2"));
  sp.add("torque",
         real_node("free: applied torque about the axis times the amplitude.", 0.0).units("N m"));
  sp.add("amplitude", amplitude_schema());
  b.add("spin", sp);
  return b;
}

SchemaNode membrane_schema() {
  SchemaNode m = map_node(
      "Quad membrane elements on a surface of the mesh, sharing its nodes, carrying cord layers "
      "(rebar: as the steel belts and body ply of a tire). The membrane has no in-plane "
      "stiffness but its cords'; each layer is a sheet of parallel cords, total Lagrangian (Green "
      "strain of the cords, objective under any rotation).");
  m.add("surface", string_node("Surface of the mesh the membrane lies on (internal surfaces "
                               "allowed).")
                       .must());
  m.add("mass_per_area", real_node("Mass of the membrane per unit area, lumped to its nodes.", 0.0)
                             .non_negative()
                             .units("kg/m^2"));
  m.add("direction",
        real_list_node("Reference direction: a cord at angle 0 runs along this vector projected "
                       "onto the surface (ignored when `axis` is given).",
                       std::vector<double>{1.0, 0.0, 0.0})
            .size(3));
  m.add("axis", real_list_node("When given, the reference direction at a point X of the surface "
                               "is the circumferential direction axis x (X - axis_point) of a "
                               "surface of revolution about this axis (a tire).")
                    .size(3));
  m.add(
      "axis_point",
      real_list_node("A point of `axis`.", std::vector<double>{0.0, 0.0, 0.0}).size(3).units("m"));
  SchemaNode l = map_node("A layer of parallel cords.");
  l.add("stiffness", real_node("Cord stiffness per unit width EA/s (axial stiffness of one cord "
                               "over the cord spacing).")
                         .must()
                         .positive()
                         .units("N/m"));
  l.add("angle", real_node("Cord angle to the reference direction, in the tangent plane "
                           "(positive from the reference direction towards normal x direction, "
                           "the normal of the surface's faces).",
                           0.0)
                     .range(-180.0, 180.0)
                     .units("deg"));
  l.add("compression_factor",
        real_node("Stiffness in compression as a fraction of the stiffness in tension (cords "
                  "buckle).",
                  1.0)
            .range(0.0, 1.0));
  m.add("layers", collection_node("Cord layers, by name.", l));
  return m;
}

SchemaNode initial_velocity_schema() {
  SchemaNode v = map_node(
      "Initial velocity of every node: `rotation`: v = velocity + angular_velocity axis x (x - "
      "point), a rigid motion (a tire that starts rolling); `none`: at rest.");
  v.add("type", enum_node("Kind of initial velocity.", {"none", "rotation"}, "none"));
  v.add("axis", real_list_node("rotation: axis direction (normalised on input).",
                               std::vector<double>{0.0, 1.0, 0.0})
                    .size(3));
  v.add("point", real_list_node("rotation: a point of the axis; default the tire's centre "
                                "(scene.mesh.tire.center) with generator tire, else the origin.")
                     .size(3)
                     .units("m"));
  v.add("angular_velocity", real_node("rotation: spin rate about the axis.", 0.0).units("rad/s"));
  v.add("velocity", real_list_node("Translational velocity added to the rotation.",
                                   std::vector<double>{0.0, 0.0, 0.0})
                        .size(3)
                        .units("m/s"));
  return v;
}

SchemaNode load_schema() {
  SchemaNode l = map_node("A distributed load on a surface of the mesh.");
  l.add("surface",
        string_node("Surface (generators: bottom top xmin xmax ymin ymax sides).").must());
  l.add("type", enum_node("`pressure`: follower pressure, positive pushes into the body.",
                          {"pressure"}, "pressure"));
  l.add("value", real_node("Pressure times the amplitude.").must().units("Pa"));
  l.add("amplitude", amplitude_schema());
  return l;
}

SchemaNode rigid_surface_schema() {
  SchemaNode r = map_node(
      "A rigid analytical master surface with a prescribed rigid motion: `plane` (point, "
      "normal: the body is on the side the normal points to) or `cylinder` (drum; contact on "
      "the outside; point on the axis).");
  r.add("type", enum_node("Surface kind.", {"plane", "cylinder"}).must());
  r.add("point", real_list_node("A point of the plane, or of the cylinder's axis.",
                                std::vector<double>{0.0, 0.0, 0.0})
                     .size(3)
                     .units("m"));
  r.add("normal",
        real_list_node("plane: normal (normalised on input).", std::vector<double>{0.0, 0.0, 1.0})
            .size(3));
  r.add("axis", real_list_node("cylinder: axis direction (normalised on input).",
                               std::vector<double>{0.0, 1.0, 0.0})
                    .size(3));
  r.add("radius", real_node("cylinder: radius.").positive().units("m"));
  r.add("velocity", real_list_node("Translational velocity times the amplitude.",
                                   std::vector<double>{0.0, 0.0, 0.0})
                        .size(3)
                        .units("m/s"));
  r.add("angular_velocity",
        real_node("cylinder: spin about its axis (right-handed) times the amplitude.", 0.0)
            .units("rad/s"));
  r.add("amplitude", amplitude_schema());
  SchemaNode sa = map_node(
      "(grip) plane: the velocity turned about the normal (right-handed) by the angle value * "
      "amplitude(t), in degrees: a road under a cornering tire (Flat-Trac style, the hub in "
      "place), whose slip angle is this angle; with a `table` amplitude the angle changes in "
      "steps during one run. The turn leaves the gap unchanged (the velocity's normal "
      "component is kept).");
  sa.add("value", real_node("Angle multiplying the amplitude.", 0.0).units("deg"));
  sa.add("amplitude", amplitude_schema());
  r.add("slip_angle", sa);
  return r;
}

SchemaNode friction_schema() {
  SchemaNode f = map_node(
      "mu = mu0 (max(p, p_floor)/p_ref)^-k f(slip_rate, T), capped at mu_max (the PCAM "
      "paper, eq. 1).");
  f.add("mu0", real_node("Friction coefficient at p = p_ref.", 1.0).non_negative());
  f.add("p_ref", real_node("Reference pressure.", 0.3e6).positive().units("Pa"));
  f.add("k", real_node("Pressure exponent.", 0.0).range(0.0, 1.0));
  f.add("p_floor", real_node("Pressure floor of the power law.", 1.0e3).positive().units("Pa"));
  f.add("mu_max", real_node("Upper bound of mu.", 3.0).positive());
  f.add("elastic_slip",
        real_node("(grip) Elastic slip tolerance as a fraction of the characteristic face "
                  "length (Abaqus: 0.005).",
                  0.005)
            .positive());
  f.add("stick_damping",
        real_node(
            "(grip) Viscous damping of the elastic stick, as a fraction of critical of "
            "the stick spring mu N / (elastic slip tolerance), at most the normal penalty, with "
            "the node's mass, on the "
            "rate of the elastic slip only (not on sliding), the tangential force staying "
            "within mu N (Abaqus/Explicit's tangential contact damping; 0.03 is its "
            "default for penalty contact). It damps the chatter of sticking nodes whose "
            "normal force oscillates (docs/theory.md, \"Stick damping\").",
            0.03)
            .range(0.0, 1.0));
  SchemaNode rt = map_node(
      "f(slip_rate, T): `none` (1), `savkoor`, `wlf_savkoor` (Savkoor with the WLF shift "
      "a_T), `table` (CSV grid, bilinear in log10 v and T).");
  rt.add("model",
         enum_node("Rate-temperature model.", {"none", "savkoor", "wlf_savkoor", "table"}, "none"));
  rt.add("f_min", real_node("savkoor: f at very low and very high slip rate.", 0.5).range(0, 1));
  rt.add("h", real_node("savkoor: width parameter.", 0.3).positive());
  rt.add("v_m", real_node("savkoor: slip rate of the peak.", 1.0e-2).positive().units("m/s"));
  rt.add("v_eps", real_node("savkoor: slip-rate floor.", 1.0e-8).positive().units("m/s"));
  rt.add("C1", real_node("wlf_savkoor: WLF C1.", 8.86).positive());
  rt.add("C2", real_node("wlf_savkoor: WLF C2.", 101.6).positive().units("K"));
  rt.add("T_ref",
         real_node("wlf_savkoor: WLF reference temperature.", 293.15).positive().units("K"));
  rt.add(
      "file",
      string_node("table: CSV file (first row: T values; first column: log10 v), relative to the "
                  "scene file."));
  f.add("rate_temperature", rt);
  return f;
}

SchemaNode contact_schema() {
  SchemaNode c = map_node(
      "Node-to-surface penalty contact of mesh surfaces on one rigid surface. Absent: no "
      "contact is built. Either one pair (the keys below) or named pairs, `contact: {NAME: "
      "{slave: ..., master: ..., ...}, ...}`, each with the keys below; named pairs add the "
      "history columns normal_force_NAME, friction_force_x_NAME (y, z), mu_eff_NAME, "
      "contact_area_NAME, max_contact_pressure_NAME, frictional_dissipation_NAME beside the "
      "totals. A node in several pairs shows, in the fields, the pair where it carries the "
      "largest normal force. The thermal model heats one pair.");
  c.if_given();
  c.add("slave", string_list_node("Slave surfaces of the mesh (`sides` = xmin+xmax+ymin+ymax).",
                                  std::vector<std::string>{"bottom"}));
  c.add("master", string_node("Name of the rigid surface (a key of scene.rigid_surfaces).").must());
  c.add("penalty_scale",
        real_node("Penalty stiffness over the element stiffness estimate.", 10.0).positive());
  c.add("damping", real_node("Normal contact damping, fraction of critical.", 0.0).range(0, 1));
  c.add("area", enum_node("Nodal contact area for the pressure in mu: `pcam` or `nodal`.",
                          {"pcam", "nodal"}, "pcam"));
  c.add("pcam_alpha",
        real_node("PCAM weight w = exp(alpha (phi - 1)), phi the mean contact share of a face's "
                  "nodes.",
                  20.0)
            .non_negative());
  c.add("pcam_gap",
        real_node("PCAM contact share of a node: 1 at gap <= 0, falling smoothly (cubic) to 0 at "
                  "a gap of pcam_gap times the node's characteristic face length (a fraction, "
                  "not a length), so that the PCAM area is continuous in the positions.",
                  0.25)
            .positive());
  c.add("pcam_floor",
        enum_node("(grip) Lower bound of a node's PCAM area: `nodal_fraction` (1e-6 of its nodal "
                  "area: it only keeps p finite) or `penetrated` (also the node's penetrated "
                  "projected area: the part of each of its quarter faces below the road, by "
                  "linear interpolation of the gaps along the face edges; it bounds the pressure "
                  "of a node whose faces are all partly lifted, such as an edge a tread rib "
                  "rolls onto).",
                  {"nodal_fraction", "penetrated"}, "nodal_fraction"));
  c.add("friction", friction_schema());
  return c;
}

SchemaNode thermal_schema() {
  SchemaNode t = map_node(
      "Surface heat equation on the contact's slave nodes, integrated with CVODE and heated "
      "by the frictional power (needs a `contact` block; docs/thermal.md).");
  t.add("enabled", bool_node("Build and run the thermal model.", false));
  t.add("model", enum_node("`columns`: 1-D conduction column per node; `layer`: one lumped layer.",
                           {"columns", "layer"}, "columns"));
  t.add("conductivity", real_node("Rubber conductivity.", 0.25).positive().units("W/m/K"));
  t.add("density", real_node("Rubber density.", 1100.0).positive().units("kg/m^3"));
  t.add("specific_heat", real_node("Rubber specific heat.", 1900.0).positive().units("J/kg/K"));
  t.add("initial_temperature", real_node("Initial temperature.", 293.15).positive().units("K"));
  t.add("road_temperature",
        real_node("Road temperature (seen through road_conductance at nodes in contact).", 293.15)
            .positive()
            .units("K"));
  t.add("road_conductance",
        real_node("Contact conductance to the road at nodes in contact, on top of the "
                  "partitioned frictional heat: h (T_road - T_s).",
                  0.0)
            .non_negative()
            .units("W/m^2/K"));
  SchemaNode p = map_node("Share beta of the frictional power that enters the rubber.");
  p.add("type", enum_node("`fixed` (beta) or `effusivity` (beta = e_r/(e_r + e_road)).",
                          {"fixed", "effusivity"}, "effusivity"));
  p.add("beta", real_node("fixed: beta.", 0.5).range(0, 1));
  p.add("road_effusivity",
        real_node("effusivity: road sqrt(k rho c).", 1500.0).positive().units("W s^0.5/m^2/K"));
  t.add("partition", p);
  SchemaNode col = map_node("columns: discretisation of each column.");
  col.add("cells", int_node("Cells per column.", 20).range(1, 10000));
  col.add("depth", real_node("Column depth.", 0.002).positive().units("m"));
  col.add("grading",
          real_node("Ratio of neighbouring cell sizes (>= 1 refines at the surface).", 1.2)
              .range(1.0, 10.0));
  t.add("columns", col);
  SchemaNode layer = map_node("layer: one lumped layer per node.");
  layer.add("thickness", real_node("Layer thickness h.", 1.0e-4).positive().units("m"));
  layer.add("bulk_conductance",
            real_node("Conductance to the bulk.", 2500.0).non_negative().units("W/m^2/K"));
  t.add("layer", layer);
  t.add("convection", real_node("Heat transfer coefficient to air at nodes out of contact.", 0.0)
                          .non_negative()
                          .units("W/m^2/K"));
  t.add("air_temperature", real_node("Air temperature.", 293.15).positive().units("K"));
  t.add("coupling_interval",
        real_node("Time between thermal syncs.", 1.0e-4).positive().units("s"));
  SchemaNode cv = map_node("CVODE (BDF) settings.");
  cv.add("rtol", real_node("Relative tolerance.", 1.0e-6).positive());
  cv.add("atol", real_node("Absolute tolerance.", 1.0e-8).positive().units("K"));
  cv.add("linear_solver",
         enum_node("Linear solver of CVODE's Newton iteration: klu, band (sparse or banded LU "
                   "of I - gamma J; one rank only: on more they become spgmr), spgmr (GMRES "
                   "with the column block-Jacobi preconditioner), columns (the column blocks "
                   "of I - gamma J solved directly, the coupling between columns left to the "
                   "Newton iteration; any number of ranks, the cheapest on large surfaces).",
                   {"klu", "band", "spgmr", "columns"}, "klu"));
  cv.add("lateral_jacobian",
         bool_node("klu/band: include the lateral (surface) conduction between nodes in the "
                   "Newton matrix (exact Newton, but 3-D fill-in); false: its column blocks.",
                   false));
  t.add("cvode", cv);
  return t;
}

SchemaNode build() {
  SchemaNode s = map_node("The scene: one simulation.");
  s.add("title", string_node("Title for logs and summary.json.", ""));
  s.add("mesh", mesh_schema());
  s.add("material", material_schema());
  s.add("element", element_schema());
  s.add("materials",
        collection_node("Named materials for scene.parts (each as scene.material). Not with "
                        "scene.material / scene.element, which make one part of all elements.",
                        material_schema()));
  s.add("parts", collection_node("Parts, by name: element set, material and formulation. "
                                 "Without it the scene is one part of all elements "
                                 "(scene.material + scene.element).",
                                 part_schema()));
  SchemaNode d = map_node("Damping.");
  d.add("mass_proportional",
        real_node("Rayleigh alpha: force -alpha m v on every node (Abaqus *DAMPING ALPHA).", 0.0)
            .non_negative()
            .units("1/s"));
  s.add("damping", d);
  s.add("constraints", collection_node("Prescribed motions, by name.", constraint_schema()));
  s.add("rigid_bodies", collection_node("Rigid bodies with a spin, by name.", rigid_body_schema()));
  s.add("membranes", collection_node("Membranes with cord layers, by name.", membrane_schema()));
  s.add("initial_velocity", initial_velocity_schema());
  s.add("loads", collection_node("Distributed loads, by name.", load_schema()));
  s.add("rigid_surfaces",
        collection_node("Rigid analytical surfaces, by name.", rigid_surface_schema()));
  s.add("contact", contact_schema());
  s.add("thermal", thermal_schema());
  SchemaNode t = map_node("Time integration (central difference).");
  t.add("end", real_node("End time.", 0.01).positive().units("s"));
  t.add("dt_safety", real_node("Stable-step safety factor.", 0.9).range(0.0, 1.0, true, false));
  t.add("dt", real_node("(grip) Fixed time step; 0 = dt_safety times the stable step. A fixed "
                        "step above the stable step is allowed (for stability studies) with a "
                        "warning.",
                        0.0)
                  .non_negative()
                  .units("s"));
  t.add("mass_scaling_dt",
        real_node("(grip) Target step for fixed mass scaling at the start; 0 = none. Elements "
                  "whose stable step is below target / dt_safety get their density scaled up "
                  "to reach it; then each node of scene.membranes whose cords' Gershgorin step "
                  "2 sqrt(m / r) (m its assembled mass, r its largest stiffness row sum) is "
                  "below target / dt_safety gets the mass m = r (target / dt_safety)^2 / 4. The "
                  "added mass is real inertia (kinetic energy, energy balance) and is reported "
                  "(summary.json added_mass_kg, grip.log). The contact penalty springs are not "
                  "scaled: with contact the step can stay below the target.",
                  0.0)
            .non_negative()
            .units("s"));
  t.add(
      "max_steps",
      int_node("(grip) Stop with an error after this many steps; 0 = no limit.", 0).range(0, 1e15));
  s.add("time", t);
  SchemaNode w = map_node("(grip) Watchdogs: a run past a limit stops with exit code 3.");
  w.add("energy_error", real_node("Limit of energy_error: the run stops when the error is "
                                  "over it at 3 history rows in a row or at the last (checked "
                                  "from step 100 on, after the start-up transient of the "
                                  "ratio).",
                                  0.5)
                            .positive());
  w.add("penetration",
        real_node("Limit of a contact node's penetration, as a fraction of the characteristic "
                  "length (mean sqrt(area)) of its slave faces: a penalty too soft for the load.",
                  0.5)
            .positive());
  w.add("max_temperature",
        real_node("Limit of the surface temperature (and its NaN check); rubber decomposes "
                  "near 600 K.",
                  1000.0)
            .positive()
            .units("K"));
  w.add(
      "wlf_clamps",
      int_node("Stop when more than this many contact-node evaluations in one step had "
               "T - T_ref below -0.99 C2, within 1 % of C2 of the WLF pole -C2 or past it (clamped "
               "to -0.99 C2); the "
               "default only counts them.",
               1000000000)
          .range(0, 1e15));
  w.add("table_clamps",
        int_node("Stop when more than this many contact-node evaluations in one step looked up "
                 "the friction table outside its slip rates or temperatures (clamped to its "
                 "edges); the default only counts them.",
                 1000000000)
            .range(0, 1e15));
  w.add("min_dt_ratio",
        real_node("Stop when the stable time step falls below this fraction of the first "
                  "step (an element crushed or distorted so far that the run would take "
                  "millions of steps; LS-DYNA's DTMIN). Checked with the stable step "
                  "(scene.time.dt = 0); 0 = no limit.",
                  1.0e-3)
            .range(0.0, 1.0, false, true));
  s.add("watchdog", w);
  SchemaNode o = map_node("Output files.");
  o.add("directory",
        string_node("Output directory, relative to the working directory (overridden by "
                    "--output).",
                    "out"));
  o.add("history_interval",
        real_node("Time between history rows; 0 = end/1000.", 0.0).non_negative().units("s"));
  o.add("field_interval",
        real_node("Time between field frames; 0 = end/10.", 0.0).non_negative().units("s"));
  o.add("checkpoint_interval",
        real_node("Time between restart checkpoints; 0 = none.", 0.0).non_negative().units("s"));
  o.add("checkpoint_at_end",
        bool_node("(grip) With checkpoint_interval > 0, also a checkpoint at the end of the run "
                  "(the last one then), so that a finished run can be continued with a later "
                  "time.end or branched into other runs with --restart; false: the last "
                  "checkpoint is the last interval's.",
                  true));
  SchemaNode aw = map_node(
      "(grip) A time window over which the contact fields are averaged: mean_contact_pressure "
      "and mean_slip_rate (time means over the window, zero out of contact included; the "
      "pressure of the area that feeds mu) and frictional_energy_per_metre (the frictional "
      "energy dissipated in the window per unit road-facing area, per metre of the road's "
      "travel under the node: the input of wear prediction). Over one revolution of a rolling "
      "tire they are its footprint maps in the tire's own frame. In every frame from the "
      "window's start on (the part run so far), zero before; end = start = 0: no window.");
  aw.add("start", real_node("Start of the window.", 0.0).non_negative().units("s"));
  aw.add("end", real_node("End of the window (after start).", 0.0).non_negative().units("s"));
  o.add("average_window", aw);
  o.add("exact_times",
        bool_node("History rows (history.csv, probes.csv) at exact multiples k * "
                  "history_interval, interpolated linearly in time between the two steps that "
                  "bracket each (energy_error recomputed from the interpolated energies, step "
                  "the later step's); the last row stays at the time reached. false: a row at "
                  "the first step at or past each multiple.",
                  false));
  {
    SchemaNode f = string_list_node(
        "Fields that the frames of fields.h5 / fields.xdmf carry (with the mesh); `part` only "
        "exists with scene.parts. Default: all.",
        frame_field_names());
    f.choices = frame_field_names();
    o.add("fields", f);
  }
  SchemaNode probe = map_node(
      "A node history: `nodes` (every node of a node set, one row each) or `at` (the node "
      "nearest to a point of the reference configuration; summary.json \"probes\" names it "
      "and its distance), one of the two. Each history row adds, per probe node, a row to "
      "probes.csv: time, probe, node, ux uy uz, vx vy vz, contact_pressure, slip_rate, "
      "surface_temperature.");
  probe.add("nodes", string_node("Node set: every node of it (generators: bottom top xmin xmax "
                                 "ymin ymax sides all)."));
  probe.add("at", real_list_node("Point in the reference configuration: the nearest node (of "
                                 "equally near ones the lowest id).")
                      .size(3)
                      .units("m"));
  o.add("probes",
        collection_node("Node histories in probes.csv, by name (none: no probes.csv).", probe));
  s.add("output", o);
  return s;
}

}  // namespace

const SchemaNode& scene_schema() {
  static const SchemaNode schema = build();
  return schema;
}

}  // namespace grip
