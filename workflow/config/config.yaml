# maglev-bridge default configuration. SI units throughout (m, s, kg, N, Pa, A, rad, Hz).
# Every value carries a source tag; "derivations §N" is a section of docs/derivations.md, "paper §Name"
# and "paper Fig. N" a section and a figure of the paper (listed there):
#   published: <where the paper or a cited source says it>
#   inferred:  <why this value; the paper's number is lost or impossible>
#   assumed:   <a choice the paper does not constrain>
# YAML 1.1 pitfall: write exponents with a sign (3.45e+10), or PyYAML reads a string; the
# schema (workflow/schemas/config.schema.yaml) rejects any that slip through.

structures:                     # what the trains cross: girder lines and their members (structure.bridge); x from each span's start
  twin_box_25:                  # the paper's twin box-girder bridge, one girder line per track (derivations §3.2)
    girder_lines_y: [-2.2, 2.2] # m; published: paper §Calculation parameters, "4.4 m between the track centrelines"
    spans: [25.0]               # m; inferred: group's 25 m Changsha girder, 5 m diaphragm pitch, exact 382/744 element counts (derivations §3.2)
    girder_dx: 0.2              # m; inferred: 125 elements per girder, exact element count (derivations §3.2)
    diaphragm_x: [0.0, 5.0, 10.0, 15.0, 20.0, 25.0]   # m; published: paper §Calculation parameters, "at 5 m intervals" (six on 25 m, derivations §3.2)
    diaphragm_dx: 0.2           # m; inferred: 22 elements per diaphragm (derivations §3.2)
    output: {span: 0, line: 0}  # published: paper §Dynamic responses, mid-span responses of the loaded girder (track 0)
  single_box_25:                # assumed: one girder of the viaduct alone: a single-track 25 m simple span of the paper's box girder
    girder_lines_y: [0.0]       # m; assumed: one track
    spans: [25.0]               # m; assumed: the paper's span
    girder_dx: 0.2              # m; assumed: the paper's mesh
    output: {span: 0, line: 0}  # assumed: mid-span
  single_box_30:                # assumed: a single-track 30 m simple span of the paper's box girder (no diaphragms)
    girder_lines_y: [0.0]       # m; assumed: one track
    spans: [30.0]               # m; assumed: a common LMS maglev span
    girder_dx: 0.2              # m; assumed: the paper's mesh
    output: {span: 0, line: 0}  # assumed: mid-span
  viaduct_3x25:                 # assumed: three simply supported 25 m box girders in sequence, single track, the F-rail continuous over the joints
    girder_lines_y: [0.0]       # m; assumed: one track
    spans: [25.0, 25.0, 25.0]   # m; assumed: the paper's span, three times
    joint_gap: 0.1              # m; assumed: expansion gap between two girder ends
    girder_dx: 0.2              # m; assumed: the paper's mesh
    output: {span: 1, line: 0}  # assumed: the middle span's centre

models:                         # a model: a structure and its track option (f_rail or none)
  A: {structure: twin_box_25, track: f_rail}   # published: paper §Modal analysis, the train-track-bridge model
  B: {structure: twin_box_25, track: none, extra_dead_load: 270.0}   # published: paper §Modal analysis, the train-bridge model; inferred: 270 kg/m = the F-rail line mass lumped on each girder (derivations §3.3)
  girder25: {structure: single_box_25, track: f_rail}   # assumed: the 25 m single girder with the paper's F-rail (free ends on the span)
  girder30: {structure: single_box_30, track: f_rail}   # assumed: the 30 m girder with the paper's F-rail
  viaduct: {structure: viaduct_3x25, track: f_rail}      # assumed: the 3 x 25 m viaduct with the paper's F-rail

bridge:                         # the sections and bearings of every structure's girders
  E: 3.45e+10                   # Pa; published: paper §Calculation parameters, C50 concrete
  nu: 0.2                       # -; assumed: concrete Poisson ratio (G = E/2.4, derivations §3.3)
  girder:                       # one box girder per track, equivalent beam (Fig. 4 lost)
    mass: 5000.0                # kg/m; inferred: derivations §3.3, concrete + second-stage dead load, no F-rail
    A: 1.87                     # m^2; inferred: derivations §3.3 realism box (2.2 m deep, 0.22 m flanges, 0.25 m webs)
    I_vertical: 1.306           # m^4; inferred: derivations §3.3 gives 1.231 for an Euler grillage; raised so this Timoshenko grillage keeps f1 = 7.0 Hz (README)
    I_lateral: 2.5              # m^4; assumed: box 2.6 m wide; only enters if in-plane DOFs are kept
    J: 1.5                      # m^4; inferred: derivations §3.3 (Bredt J of the realism box is 1.38)
    shear_area_vertical: 1.0    # m^2; inferred: two 0.25 m webs x 2.0 m clear depth (BEAM188 is Timoshenko, derivations §3.5)
    shear_area_lateral: 0.8     # m^2; assumed: flanges 2.6 + 1.9 m x 0.22 m x 5/6; only with in-plane DOFs
    polar_mass: 5000.0          # kg m^2/m; inferred: derivations §8 (radius of gyration 1.0 m)
    timoshenko: 1.0             # -; inferred: BEAM188 is Timoshenko (derivations §3.5): the shear areas and rotary inertia above in full; 0 = Euler-Bernoulli (an unknown of the identification)
  diaphragm:
    thickness: 0.3              # m; published: paper §Calculation parameters, "diaphragm plates of thickness 0.3 m"
    depth: 0.6                  # m; inferred: effective depth calibrated to the 1.87 mm load sharing (derivations §3.3)
    density: 2600.0             # kg/m^3; assumed: reinforced concrete
  supports:
    torsion_restrained: true    # inferred: torsional bearings; free twist drops mode 2 to 7.76 Hz (derivations §10)
  restrain_in_plane: true       # assumed: vertical study; planar grillage, in-plane DOFs decouple exactly
  damping:                      # Rayleigh damping of the track-bridge modes (eq. 8a); values lost
    zeta: 0.02                  # -; assumed: 2 % at both anchor frequencies (derivations §2 (8a))
    f_pair: [7.0, 70.0]         # Hz; assumed: the fundamental and the F-rail local band (derivations §2)

track:                          # one merged F-rail line per track (paper §Modal analysis: left and right F-rails superimposed)
  E_steel: 2.1e+11              # Pa; published: paper §Calculation parameters, "2.1 x 10^5 MPa"
  nu_steel: 0.3                 # -; assumed
  density_steel: 7850.0         # kg/m^3; assumed
  bed_end_distance: 0.6         # m; inferred: 21 rail beds at 1.2 m centred on the 25 m span (derivations §3.2): the first 0.6 m from each girder end
  rail_dx: 0.15                 # m; inferred: 160 elements per track, exact element count (derivations §3.2)
  support_spacing: 1.2          # m; published: paper §Calculation parameters, "rail beds installed at a distance of 1.2 m"
  I_rail_each: 6.4e-6           # m^4; inferred: EI_track = 2.67e6 N m^2 fitted to 67.2/70.2/74.3 Hz at 7.2/6.0/4.2 m (derivations §4)
  rail_timoshenko: 1.0          # -; inferred: BEAM188 F-rail with 5/6 A shear area and rho I rotary inertia in full; 0 = Euler-Bernoulli (an unknown of the identification)
  A_rail_each: 7.0e-3           # m^2; inferred: ~55 kg/m F-rail (derivations §4)
  m_track: 270.0                # kg/m; inferred: F-rails + steel sleepers + reaction plates; needed for 58-75 Hz and 0.467 mm (derivations §4)
  k_support: 6.0e+7             # N/m per rail bed per track; inferred: the "120 kN/m" of paper §Calculation parameters is physically impossible (derivations §4)
  rail_height: 1.3              # m; assumed: F-rail axis above the girder axis: ~0.9 m from the 2.2 m box's centroid to its top (derivations §3.3) + ~0.4 m bed, sleeper and F-rail; enters only with bed_longitudinal_stiffness > 0
  bed_longitudinal_stiffness: 0.0   # N/m per rail bed per track; assumed: uz-only beds as the paper's COMBIN14 springs (derivations §3.2); > 0 holds the rail along x at rail_height (composite action, study composite_action)
  fastener_damping: 0.0         # N s/m per rail bed per track; assumed: the paper names no rail-pad damping (0 = off; identified in `identification`)
  rail_ends: free               # -; inferred: the 744 elements imply a rail over 0.6-24.6 m with free ends on the span (derivations §3.2); `continuous` for comparison
  approach_length: 6.0          # m; assumed: with rail_ends continuous, the rail runs on 5 beds beyond each end (rail-on-bed decay length ~0.7 m)

modal:
  f_max: 150.0                  # Hz; inferred: cut-off above the 55-75 Hz local band and the 80 Hz filter
  truncation: augmented         # -; assumed: the modes above f_max enter as residual flexibility, the pseudo-modes below augmented_f_max with their own inertia (modal-truncation augmentation; README "Modal truncation"); `static` keeps them all quasi-static, `none` drops them
  augmented_f_max: 400.0        # Hz; assumed: the F-rail modes to ~400 Hz that point loads drive (results/studies/convergence.csv); below sqrt(12 period_error) / (2 pi dt), the frequency dt resolves to the 1 % period error
  local_energy_share: 0.5       # -; assumed: a mode is "local" when more than half its kinetic energy is in the F-rail
  fig06_f_max: 100.0            # Hz; published: paper Fig. 6, "modal distribution of model A within 100 Hz"
  fig13_wavelengths: [7.2, 6.0, 4.2]   # m; published: paper Fig. 13 / Table 2
  table2_wavelengths: [12.0, 9.6, 7.2, 6.0, 4.8, 4.2]   # m; assumed: the six local modes of Table 2 (values lost): the three named in the text and three longer ones
vehicle: changsha               # -; assumed: the paper's train runs every case that names no vehicle (an entry of vehicles)
vehicles:                       # what crosses the structures: a type (maglev_bridge.vehicle.registry) and its parameters (README "Vehicles and benchmarks")
  changsha: {type: ems_modules}   # published: the paper's Changsha line 3-car train, the sections train, electromagnet and controller as they stand
  beijing_s1:                   # the Beijing Line S1 LMS train (CRRC Tangshan); only what differs from changsha
    type: ems_modules           # -; published: EMS levitation modules on the same LMS technology as changsha's (China Daily, 15 June 2017)
    train:
      n_vehicles: 6             # -; published: "has six cars" (China Daily, 15 June 2017, Beijing Line S1)
      module_pitch: 3.0         # m; inferred: "each car is 15 meters long" (beijingholiday.com, Beijing Line S1) / 5 modules, contiguous as changsha's
      l_s: 0.75                 # m; inferred: four contiguous magnets fill the 3.0 m pitch, as changsha's (derivations §10)
  changsha_passive: {type: ems_modules, levitation: passive}   # derived: changsha with each force point's gap control replaced by its passive linearisation at rest (same masses and air springs; study `vehicles`)
  yang_yau: {type: sprung_mass, mass: 5750.0, stiffness: 1.595e+6, damping: 0.0}   # published: the sprung mass of Yang & Yau (1997), J. Struct. Eng. (tests/contracts/yang_yau_1997.yaml)
  two_forces: {type: moving_force, force: 1.0e+5, count: 2, spacing: 4.0}   # assumed: two constant 100 kN forces 4 m apart, the closed-form limit of any vehicle (Fryba 1972)

train:                          # Table 1 is lost: every value inferred (derivations §5); 3 cars x 5 modules
  n_vehicles: 3                 # -; published: Changsha line 3-car train (derivations §5, ecns.cn)
  modules_per_vehicle: 5        # -; published: paper §LMS maglev train model, "five pairs of suspension frames for each vehicle"
  module_pitch: 3.2             # m; inferred: 16 m car / 5, contiguous modules = the uniform load model of paper §LMS maglev train model
  M_cb: 5200.0                  # kg; inferred: car-body share per module, 33 t loaded car / 5 (derivations §5)
  M_sb: 1400.0                  # kg; inferred: frame pair with magnets (derivations §5)
  J_sb: 1000.0                  # kg m^2; inferred: ~M_sb L^2/12 with a 2.8 m module (derivations §8)
  K_b: 3.35e+5                  # N/m per air-spring position (L+R); inferred: body bounce 1.69 Hz = Fig. 12 peak (derivations §5)
  C_b: 1.0e+4                   # N s/m per position; inferred: body-bounce damping ratio ~0.15 (derivations §7.4)
  d_s: 0.95                     # m; inferred: air springs near the module ends, half spacing (derivations §8)
  l_s: 0.80                     # m; inferred: paper §LMS maglev train model, "uniform load model" (paper Fig. 2c): four contiguous 0.8 m magnets fill the 3.2 m pitch (derivations §10; 0.70 leaves 0.4 m load gaps)

electromagnet:                  # per physical magnet; a force point is a left + right pair
  turns: 360                    # -; literature-unverified: typical LMS coil (derivations §5)
  pole_area: 0.0196             # m^2 per pole face; inferred: 0.028 m x 0.70 m (derivations §5)
  c0: 0.008                     # m; published: paper §Introduction, "rated suspension gap ... ~8-10 mm" (8 chosen)
  magnets_per_point: 2          # -; published: paper §LMS maglev train model, "four pairs of electromagnets per frame pair"
  load_model: spread            # -; inferred: paper §LMS maglev train model, "uniform load model" (paper Fig. 2c); eq. (7) as printed is `point` (derivations §2 (7))

controller:                     # Shi et al. (2007) structure; gains inferred (derivations §5, §7.4)
  kp: 4140.0                    # A/m; inferred: kp c0 / i0 = 1.30 > 1 (levitation stiffness 1.21e6 N/m per point), <= c0 / (c0 - gap_limits[0]) (a positive current at every accepted gap, derivations §7.4)
  kv: 16.2                      # A s/m; inferred: frame modes damped ~0.56 (derivations §7.4)
  ka: 0.02                      # A s^2/m; inferred: small acceleration feedback (derivations §8)
  ki: 0.0                       # A/(m s); inferred: integral optional, stable up to 3e4 (derivations §7.4)
  observer:
    omega: 314.16               # rad/s; inferred: 50 Hz complementary observer (derivations §8)
    zeta: 0.7                   # -; inferred (derivations §8)

simulation:
  dt: 1.25e-4                   # s; inferred: convergence study (README): halving it moves the 80 Hz peaks < 1 %; 5e-4 is off 7 % (bridge A)
  newmark: {beta: 0.25, gamma: 0.5}   # -; published: paper §Solving the dynamic interaction model (Newmark-beta); average acceleration assumed
  approach: 0.5                 # m; assumed: the nose starts this far before the span, levitating at rest
  free_vibration: 1.0           # s; assumed: at least 1 s of free vibration after the tail leaves (the record ends at rest)
  tolerance: 1.0e-7             # -; assumed: force iteration stops at max|df| < tol * f0 (1.6 mN); 1e-9 changes no digit
  max_iterations: 30            # -; assumed: a step that needs more stops the run with an error
  gap_limits: [0.002, 0.016]    # m; assumed: a gap outside this range means lost levitation: stop
  shape_step: 0.01              # m; assumed: tabulation step of the magnet-averaged mode shapes
  output_stride: 1              # -; assumed: histories stored at every step (metrics and figures exact); raise it for slow runs (README "Time step and memory")
  memory_limit: 4.0e+9          # bytes; assumed: largest history memory of one run (four runs per SLURM job fit in 24 GB)
  dt_guard:                     # README "Time step and memory": a dt that breaks one of these is refused, naming simulation.dt
    period_error: 0.01          # -; assumed: Newmark period elongation (omega dt)^2/12 allowed at the highest kept mode and the observer bandwidth (Hughes 1987, sec. 9.3)
    samples_per_cutoff: 20      # -; assumed: stored samples per period of the highest low-pass cut-off (a peak is low by at most 1 - cos(pi/20) = 1.2 %)
    convergence_error: 0.02     # -; assumed: largest Richardson estimate of the dt error of an 80 Hz peak in the convergence study (rule convergence refuses a dt above it, naming simulation.dt)

irregularity:                   # random guideway profile for cases with irregularity_seed (the paper has none)
  psd:                          # FRA vertical-profile PSD S = k A_v Oc^2 / (O^2 (O^2 + Oc^2)) [m^2/(rad/m)]
    A_v: 3.39e-6                # m^2 rad/m; literature-unverified: FRA class 6 (0.0339 cm^2 rad/m), the PSD Yau (2009) used for maglev guideways
    Omega_c: 0.8245             # rad/m; literature-unverified: FRA vertical profile
    k: 0.25                     # -; literature-unverified: FRA vertical profile
  wavelengths: [1.0, 80.0]      # m; assumed: band of the profile (longer waves are tracked by the levitation control)
  n_waves: 2000                 # -; assumed: spectral-representation terms (jittered, random phases)
  approach: 30.0                # m; assumed: the nose starts this far before the span on an irregular run
  taper: 10.0                   # m; assumed: the profile is tapered in over the first metres ahead of the nose
  grid_step: 0.01               # m; assumed: tabulation step of the magnet-averaged profile

studies:                        # each study: one entry here + one rule (README "Adding a study")
  speed_sweep:
    models: [A, B]              # assumed: both models
    speeds_kmh: {start: 40.0, stop: 160.0, step: 10.0}   # km/h; assumed: LMS operating range around the paper's 100 km/h
  irregularity:
    models: [A, B]              # assumed: both models
    speed_kmh: 100.0            # km/h; published: the paper's speed
    seeds: [1, 2, 3, 4, 5]      # -; assumed: five profiles give the spread
  track_parameters:
    model: A                    # assumed: the F-rail exists in model A only
    speed_kmh: 100.0            # km/h; published: the paper's speed
    k_support: [3.0e+7, 4.5e+7, 6.0e+7, 8.0e+7, 1.2e+8]   # N/m; assumed: around the inferred 6e7 (1.2e8 = the paper's "120" read as kN/mm)
    support_spacing: [0.8, 1.0, 1.2, 1.4, 1.6]          # m; assumed: around the published 1.2 m (multiples of the 0.2 m girder mesh)
  composite_action:             # the F-rail held longitudinally by its beds (derivations §3.4): f1_A - f1_B and the rows against the stiffness
    model: A                    # assumed: the model with the F-rail
    reference: B                # published: the paper compares f1 of A and B
    speed_kmh: 100.0            # km/h; published: the paper's speed
    bed_longitudinal_stiffness: [0.0, 3.0e+6, 1.2e+7, 4.0e+7, 1.44e+8, 5.0e+8, 1.0e+10]   # N/m per rail bed per track; assumed: uz-only, the physical range and the fully composite limit
    physical_range: [1.2e+7, 1.44e+8]   # N/m per rail bed per track; literature-unverified: EN 1991-2 6.5.4.4 / UIC 774-3 track resistance 20-60 kN/m per m of track up to 2 mm (ballasted) or 0.5 mm (direct fastening) slip, x 1.2 m bed spacing

  viaduct:                      # structures against speed: the viaduct's middle span against single spans
    models: [girder25, girder25_cont, viaduct, girder30]   # assumed: the viaduct's girder alone (free, continuous rail), the viaduct, a longer span
    speeds_kmh: {start: 80.0, stop: 120.0, step: 20.0}   # km/h; assumed: around the paper's 100 km/h

sweeps:                         # studies of config alone (README "Adding a study"): a table and a figure each
  vehicles:                     # the paper's train against Beijing S1's and against its own passive idealisation
    models: [A, B]              # assumed: both models
    speeds_kmh: {start: 60.0, stop: 160.0, step: 20.0}   # km/h; assumed: the LMS operating range
    vehicles: [changsha, beijing_s1, changsha_passive]   # assumed: the shipped EMS trains and the passive one

variants:                       # named model variants: a base model plus overrides (README "Adding a study")
  A_cont: {base: A, track: {rail_ends: continuous}}   # assumed: the F-rail runs on over rigid approach beds (Fig. 11 for both rail ends)
  girder25_cont: {base: girder25, track: {rail_ends: continuous}}   # assumed: the 25 m girder with the rail on over rigid approaches (study viaduct: isolates the free rail ends)
  A_eb: {base: A, bridge: {girder: {timoshenko: 0.0}}, track: {rail_timoshenko: 0.0}}   # assumed: model A with Euler-Bernoulli girders and F-rail (the model-form limit of the UQ's beam-theory unknowns)
  B_eb: {base: B, bridge: {girder: {timoshenko: 0.0}}}   # assumed: model B with Euler-Bernoulli girders

cases:                          # name: model, underscore, speed in km/h (README "Adding a case")
  A_100: {model: A, speed_kmh: 100.0}   # published: paper §Dynamic responses, 100 km/h, model A
  B_100: {model: B, speed_kmh: 100.0}   # published: paper §Dynamic responses, 100 km/h, model B
  A_100_L7.2: {model: A, speed_kmh: 100.0, local_wavelengths: [7.2]}   # published: Fig. 16, global modes + the 7.2 m local mode
  A_100_L6.0: {model: A, speed_kmh: 100.0, local_wavelengths: [6.0]}   # published: Fig. 16, global modes + the 6.0 m local mode
  A_100_L4.2: {model: A, speed_kmh: 100.0, local_wavelengths: [4.2]}   # published: Fig. 16, global modes + the 4.2 m local mode
  A_cont_100: {model: A_cont, speed_kmh: 100.0}   # assumed: model A with a continuous F-rail (Fig. 11, rail ends)
  A_eb_100: {model: A_eb, speed_kmh: 100.0}   # assumed: the Euler-Bernoulli limit of model A (paper section 8, model form)
  B_eb_100: {model: B_eb, speed_kmh: 100.0}   # assumed: the Euler-Bernoulli limit of model B

identification:                 # the paper's unknowns, fitted to named reported rows (maglev_bridge.analysis.identification)
  speed_kmh: 100.0              # km/h; published: the paper's runs
  unknowns:                     # name: dotted config key, plausible range or choices, and the source of that range
    load_model:
      key: electromagnet.load_model
      choices: [point, spread]
      source: "derivations §2 (7): eq. (7) as printed applies point forces; the uniform load model (paper Fig. 2c) spreads them"
    fastener_damping:
      key: track.fastener_damping
      range: [0.0, 6.0e+4]      # N s/m per rail bed per track
      source: "literature-unverified: rubber rail pads, loss factor 0.1-0.3 at the 70 Hz local band (c = eta k / omega = 1.4e4-4.1e4 N s/m at k = 6e7 N/m); vehicle-track models use up to ~5e4-7.5e4 per pad (Zhai)"
    zeta:
      key: bridge.damping.zeta
      range: [0.01, 0.03]       # -
      source: "EN 1991-2 Table 6.6: 1.0 % for prestressed concrete spans >= 20 m (lower bound); 3 % an upper value for concrete with track (derivations §2 (8a) proposes 2 %)"
    f_anchor:
      key: bridge.damping.f_pair.1
      range: [50.0, 100.0]      # Hz
      source: "assumed: the upper Rayleigh anchor sits in or above the 55-75 Hz local band, below the first mode above 100 Hz"
    magnet_length:
      key: train.l_s
      range: [0.70, 0.80]       # m
      source: "derivations §5: 0.70 m pole length (pole_area 0.028 x 0.70 m); 0.80 m contiguous magnets fill the 3.2 m module (derivations §10)"
    observer_omega:
      key: controller.observer.omega
      range: [314.16, 1256.6]   # rad/s
      source: "derivations §8: 50 Hz observer; derivations §10: 100-200 Hz observers keep the F-rail/magnet mode damped"
    girder_timoshenko:
      key: bridge.girder.timoshenko
      range: [0.0, 1.0]         # -
      source: "model form: 0 = Euler-Bernoulli girders, 1 = the inferred Timoshenko section (webs as shear area, derivations §3.3; BEAM188, derivations §3.5); docs/model.md, UQ, gives what the limit moves"
    rail_timoshenko:
      key: track.rail_timoshenko
      range: [0.0, 1.0]         # -
      source: "model form: 0 = an Euler-Bernoulli F-rail, 1 = its 5/6 A shear area and rho I rotary inertia (BEAM188, derivations §3.5); with the girders', the shear and rotary terms an Euler-Bernoulli model leaves out"
  fit: [bridge_acc80_A, rail_acc80_A]   # -; assumed: model A's 80 Hz rows, which the unknowns set (derivations §10); every other row validates
  prior_weight: 0.1             # -; assumed: cost of moving a ranged unknown across its whole range from the config's value (a fit row at its tolerance edge costs 1)
  design_per_choice: 32         # -; assumed: Latin-hypercube samples per load model
  batches: 4                    # -; assumed: design jobs (each runs its share in one process)
  refine_evaluations: 40        # -; assumed: Nelder-Mead evaluations from the best design point
  seed: 2019                    # -; assumed: seed of the design
  identified:                   # the DAG runs these as variants A_id / B_id; tests check they equal results/identification/identified.yaml
    load_model: point           # -; identified: rule identify (the spread load's design maxima fall short of the fit rows: paper/differences.yaml, bridge_acc80_A, from results/identification/design.csv)
    fastener_damping: 13210.0   # N s/m; identified: rule identify, Nelder-Mead from the best point of the identification's and the UQ's designs
    zeta: 0.01647               # -; identified: rule identify
    f_anchor: 96.91             # Hz; identified: rule identify
    magnet_length: 0.7457       # m; identified: rule identify
    observer_omega: 633.7       # rad/s; identified: rule identify (101 Hz)
    girder_timoshenko: 1.0      # -; identified: rule identify (the inferred Timoshenko girders)
    rail_timoshenko: 0.008302   # -; identified: rule identify (a nearly Euler-Bernoulli F-rail)

uq:                             # bands and Sobol' indices per scenario (load model) over the identification's unknowns (maglev_bridge.analysis.uq)
  runs_per_scenario: 64         # -; assumed: scrambled Sobol' points per load model (a power of two); with the identification's 32 per load model, 96 runs per scenario (128 measured: no narrower intervals, README)
  batches: 4                    # -; assumed: UQ jobs (each runs its share of samples in one process)
  seed: 7                       # -; assumed: seed of the scrambled Sobol' sequence, the folds and the bootstrap
  surrogate:                    # polynomial chaos per row and scenario (maglev_bridge.analysis.surrogate)
    max_order: 2                # -; assumed: highest total order (C(7 + 2, 2) terms in 7 unknowns at order 2; the runs per scenario support up to 2 at 2 runs per term)
    bootstrap: 200              # -; assumed: refits on resampled runs for the 95 % intervals
    folds: 8                    # -; assumed: held-out folds of the validation (12 runs each)

metrics:                        # post-processing (maglev_bridge.analysis.metrics)
  lowpass: [20.0, 80.0]         # Hz; published: paper Figs. 9-10 (4th-order zero-phase Butterworth assumed); add any cut-off (ascending, keeping the paper's): each is a result key per line, a study column and a speed-sweep panel
  spectrum_resolution: 0.01     # Hz; assumed: zero-padded line spacing (the record starts and ends at rest)
  side_band_width: 15.0         # Hz; assumed: neighbouring bands that set the floor of a peak's prominence
  prominence: 3.0               # -; assumed: a "distinct peak" stands 3x above its neighbourhood's median
  acc_bands:
    fundamental: [2.0, 20.0]    # Hz; published: paper Fig. 9b, "dominant band within 10 Hz", peak at 7 Hz
    local: [55.0, 75.0]         # Hz; published: paper Fig. 10b-c, the F-rail local band
  force_bands:
    low: [0.5, 5.0]             # Hz; published: paper Fig. 12a, the 1.7 Hz peak
    frame: [5.0, 20.0]          # Hz; published: paper Fig. 16, the ~10 Hz peak
    local: [55.0, 75.0]         # Hz; published: paper Figs. 12b and 16, the 55-75 Hz peak
  ringing_limit: 0.05           # -; assumed: a record ending above 5 % of its peak (over the last period of its lowest band's peak) is flagged in end_share_warnings and the paper: its spectral amplitudes are those of a cut record

paper:                          # which cases the regenerated paper reads
  cases: {A: A_100, B: B_100}   # published: paper §Dynamic responses, models A and B at 100 km/h
  local_study_case: A_100       # published: paper Figs. 14-15 come from the model A run
  rail_ends_case: A_cont_100    # assumed: model A with the F-rail continuous over approach beds (Fig. 11 for both rail ends)
  euler_cases: {A: A_eb_100, B: B_eb_100}   # assumed: the Euler-Bernoulli limits of models A and B (section 8, model form)
  local_wavelengths: [7.2, 6.0, 4.2]   # m; published: paper Figs. 13-16
  single_mode_cases: {"7.2": A_100_L7.2, "6.0": A_100_L6.0, "4.2": A_100_L4.2}   # published: paper Fig. 16
  fig14_wavelengths: [7.2, 4.2]  # m; published: paper Fig. 14 shows the 7.2 and 4.2 m modes
