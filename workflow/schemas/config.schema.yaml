$schema: "https://json-schema.org/draft/2020-12/schema"
description: maglev-bridge configuration (SI units; see workflow/config/config.yaml for sources)
type: object
additionalProperties: false
required: [structures, models, bridge, track, modal, vehicle, vehicles, train, electromagnet, controller, simulation, cases, metrics, paper, irregularity]

$defs:
  pos: {type: number, exclusiveMinimum: 0}
  study_sweep:
    type: object
    additionalProperties: false
    required: [models, speeds_kmh]
    properties:
      models: {type: array, items: {type: string}, minItems: 1, description: "entries of models"}
      speeds_kmh:
        oneOf:
          - {type: array, items: {type: number, minimum: 1, maximum: 600}, minItems: 1}
          - type: object
            additionalProperties: false
            required: [start, stop, step]
            properties:
              start: {type: number, minimum: 1, maximum: 600}
              stop: {type: number, minimum: 1, maximum: 600}
              step: {type: number, exclusiveMinimum: 0, maximum: 600}
        description: "speeds [km/h]: a list or {start, stop, step}"
      vehicles: {type: array, items: {type: string}, minItems: 1, uniqueItems: true, description: "entries of vehicles, each run at every model and speed (default: the config's vehicle)"}
      parameter:
        type: object
        additionalProperties: false
        required: [key, values]
        description: "a config key swept over values: one model variant per value and model (pipeline.cases.sweep_axes)"
        properties:
          key: {type: string, pattern: "^(bridge|track|train|electromagnet|controller)(\\.[A-Za-z0-9_]+)+$", description: "a dotted config key under bridge, track, train, electromagnet or controller"}
          values: {type: array, minItems: 1, uniqueItems: true, description: "its values (SI), each validated as that key"}
  study_speed_sweep: {$ref: "#/$defs/study_sweep"}
  study_irregularity:
    type: object
    additionalProperties: false
    required: [models, speed_kmh, seeds]
    properties:
      models: {type: array, items: {type: string}, minItems: 1, description: "entries of models"}
      speed_kmh: {type: number, minimum: 1, maximum: 600, description: "speed [km/h]"}
      seeds: {type: array, items: {type: integer, minimum: 0}, minItems: 1, description: "profile seeds [-]"}
  study_track_parameters:
    type: object
    additionalProperties: false
    required: [model, speed_kmh, k_support, support_spacing]
    properties:
      model: {type: string, description: "a model with the F-rail (an entry of models)"}
      speed_kmh: {type: number, minimum: 1, maximum: 600, description: "speed [km/h]"}
      k_support: {type: array, items: {type: number, minimum: 1.0e+5, maximum: 1.0e+10}, minItems: 1, description: "fastener stiffnesses [N/m]"}
      support_spacing: {type: array, items: {type: number, minimum: 0.2, maximum: 5}, minItems: 1, description: "rail-bed spacings [m]"}
  study_composite:
    type: object
    additionalProperties: false
    required: [model, reference, speed_kmh, bed_longitudinal_stiffness, physical_range]
    properties:
      model: {type: string, description: "a model with the F-rail (an entry of models)"}
      reference: {type: string, description: "the model whose f1 the study compares with (an entry of models)"}
      speed_kmh: {type: number, minimum: 1, maximum: 600, description: "speed [km/h]"}
      bed_longitudinal_stiffness: {type: array, items: {type: number, minimum: 0, maximum: 1.0e+13}, minItems: 1, description: "longitudinal stiffnesses per rail bed per track [N/m]"}
      physical_range: {type: array, items: {type: number, minimum: 0, maximum: 1.0e+13}, minItems: 2, maxItems: 2, description: "[low, high] of a physical stiffness [N/m]"}

properties:
  run: {type: string, description: "name of this config's results folder, results/runs/<run>/ (pipeline.folders); unset: results/ for the default config, else the stems of the config files given"}
  structures:
    type: object
    description: "what the trains cross, by its members (structure.bridge); x of a member from its span's start [m]"
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [girder_lines_y, spans, girder_dx, output]
      properties:
        girder_lines_y: {type: array, minItems: 1, items: {type: number, minimum: -20, maximum: 20}, description: "y of the girder lines, one per track, ascending [m]"}
        spans: {type: array, minItems: 1, items: {type: number, minimum: 5, maximum: 200}, description: "girder lengths in sequence, each simply supported [m]"}
        joint_gap: {type: number, minimum: 0, maximum: 1, description: "gap between two girders in sequence [m]; > 0 with more than one span"}
        girder_dx: {type: number, minimum: 0.01, maximum: 5, description: "girder element length [m]"}
        diaphragm_x: {type: array, items: {type: number, minimum: 0}, description: "diaphragm positions on every span, from its start [m]; needs two girder lines"}
        diaphragm_dx: {type: number, minimum: 0.01, maximum: 5, description: "diaphragm element length [m]"}
        bearings_x: {type: array, minItems: 2, items: {type: number, minimum: 0}, description: "bearing positions on every span, from its start, ascending [m]; default both ends (inside them: overhangs)"}
        output:
          type: object
          additionalProperties: false
          description: "where the bridge and F-rail responses are recorded"
          properties:
            span: {type: integer, minimum: 0, description: "span index (0 = the first crossed)"}
            line: {type: integer, minimum: 0, description: "girder line index (0 = the loaded track)"}
            x: {type: number, minimum: 0, description: "from the span's start [m]; default its centre"}
      dependentRequired: {diaphragm_x: [diaphragm_dx]}

  models:
    type: object
    description: "a model: a structure entry and its track option, or a modal basis from another FE program (docs/modal-basis.md)"
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9]*(_[A-Za-z][A-Za-z0-9]*)*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [track]  # and structure, or basis with output and length (pipeline.config)
      properties:
        structure: {type: string, description: "an entry of structures"}
        track: {enum: [f_rail, none], description: "f_rail: the F-rail of section track on every girder line; none: the magnets act on the girder"}
        extra_dead_load: {type: number, minimum: 0, maximum: 5000, description: "non-structural mass on each girder [kg/m] (model B: the F-rail's)"}
        basis: {type: string, minLength: 1, description: "an imported modal basis: a CSV folder or a .uff/.unv file, relative to the working directory (docs/modal-basis.md)"}
        output: {type: object, additionalProperties: false, required: [line, x], properties: {line: {type: integer, minimum: 0}, x: {type: number, minimum: 0}}, description: "the imported basis' output point: girder line and x [m]"}
        length: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "length the train crosses from x = 0 [m] (imported basis)"}
        truncation: {enum: [none, static, augmented], description: "an imported basis' modes above modal.f_max: none, the default and the only one it can take (no static flexibility in the file); a structure model follows modal.truncation"}

  bridge:
    type: object
    additionalProperties: false
    required: [E, nu, girder, diaphragm, supports, restrain_in_plane, damping]
    properties:
      E: {type: number, minimum: 1.0e+10, maximum: 1.0e+11, description: "concrete Young's modulus [Pa]"}
      nu: {type: number, minimum: 0, maximum: 0.5, description: "concrete Poisson ratio [-]"}
      girder:
        type: object
        additionalProperties: false
        required: [mass, A, I_vertical, I_lateral, J, shear_area_vertical, shear_area_lateral, polar_mass, timoshenko]
        properties:
          mass: {type: number, minimum: 500, maximum: 50000, description: "girder mass per length [kg/m]"}
          A: {type: number, minimum: 0.1, maximum: 20, description: "girder section area [m^2]"}
          I_vertical: {type: number, minimum: 0.01, maximum: 50, description: "second moment for vertical bending [m^4]"}
          I_lateral: {type: number, minimum: 0.01, maximum: 100, description: "second moment for lateral bending [m^4]"}
          J: {type: number, minimum: 0.01, maximum: 100, description: "torsion constant [m^4]"}
          shear_area_vertical: {type: number, exclusiveMinimum: 0, description: "shear area for vertical shear [m^2]; a huge value gives Euler-Bernoulli"}
          shear_area_lateral: {type: number, exclusiveMinimum: 0, description: "shear area for lateral shear [m^2]"}
          polar_mass: {type: number, minimum: 0, maximum: 1.0e+6, description: "torsional mass moment per length [kg m^2/m]"}
          timoshenko: {type: number, minimum: 0, maximum: 1, description: "share of the shear flexibility and rotary inertia kept: 1 = Timoshenko, 0 = Euler-Bernoulli [-]"}
      diaphragm:
        type: object
        additionalProperties: false
        required: [thickness, depth, density]
        properties:
          thickness: {type: number, minimum: 0.05, maximum: 3, description: "diaphragm thickness along x [m]"}
          depth: {type: number, minimum: 0.05, maximum: 5, description: "effective vertical depth [m]"}
          density: {type: number, minimum: 1000, maximum: 10000, description: "density [kg/m^3]"}
      supports:
        type: object
        additionalProperties: false
        required: [torsion_restrained]
        properties:
          torsion_restrained: {type: boolean, description: "torsional bearings at the girder ends"}
      restrain_in_plane: {type: boolean, description: "hold ux, uy, rz of girders and diaphragms (vertical study)"}
      damping:
        type: object
        additionalProperties: false
        required: [zeta, f_pair]
        properties:
          zeta: {type: number, minimum: 0, maximum: 0.2, description: "Rayleigh damping ratio at both anchor frequencies [-]"}
          f_pair: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1000}, description: "Rayleigh anchor frequencies [Hz]"}

  track:
    type: object
    additionalProperties: false
    required: [E_steel, nu_steel, density_steel, bed_end_distance, rail_dx, support_spacing, I_rail_each,
               A_rail_each, rail_timoshenko, m_track, k_support, rail_height, bed_longitudinal_stiffness, fastener_damping, rail_ends,
               approach_length]
    properties:
      E_steel: {type: number, minimum: 1.0e+11, maximum: 3.0e+11, description: "F-rail Young's modulus [Pa]"}
      nu_steel: {type: number, minimum: 0, maximum: 0.5, description: "steel Poisson ratio [-]"}
      density_steel: {type: number, minimum: 1000, maximum: 20000, description: "steel density [kg/m^3]"}
      bed_end_distance: {type: number, minimum: 0, maximum: 10, description: "first rail bed from each girder end [m]"}
      rail_dx: {type: number, minimum: 0.01, maximum: 2, description: "F-rail element length [m]"}
      support_spacing: {type: number, minimum: 0.3, maximum: 5, description: "rail bed (fastener) spacing [m]"}
      I_rail_each: {type: number, minimum: 1.0e-7, maximum: 1.0e-3, description: "second moment of one F-rail [m^4]"}
      rail_timoshenko: {type: number, minimum: 0, maximum: 1, description: "share of the F-rail's shear flexibility and rotary inertia kept: 1 = Timoshenko, 0 = Euler-Bernoulli [-]"}
      A_rail_each: {type: number, minimum: 1.0e-4, maximum: 0.1, description: "area of one F-rail [m^2]"}
      m_track: {type: number, minimum: 10, maximum: 5000, description: "vibrating track mass per length and track [kg/m]"}
      k_support: {type: number, minimum: 1.0e+5, maximum: 1.0e+10, description: "fastener stiffness per rail bed per track [N/m]"}
      rail_height: {type: number, minimum: 0, maximum: 5, description: "height of the F-rail axis above the girder axis [m]; enters only with bed_longitudinal_stiffness > 0"}
      bed_longitudinal_stiffness: {type: number, minimum: 0, maximum: 1.0e+13, description: "longitudinal spring per rail bed per track at the rail axis [N/m]; 0 = uz-only beds"}
      fastener_damping: {type: number, minimum: 0, maximum: 1.0e+6, description: "dashpot in parallel with each fastener spring, per rail bed per track [N s/m]; 0 = none"}
      rail_ends: {enum: [free, continuous], description: "free: the F-rail ends on the structure, at its first and last rail bed; continuous: it runs on over rigid approach beds"}
      approach_length: {type: number, minimum: 0, maximum: 50, description: "F-rail length beyond the first and last rail bed with rail_ends continuous [m]"}

  modal:
    type: object
    additionalProperties: false
    required: [f_max, truncation, augmented_f_max, local_energy_share, fig06_f_max, fig13_wavelengths, table2_wavelengths]
    properties:
      f_max: {type: number, minimum: 10, maximum: 1000, description: "modal cut-off frequency [Hz]"}
      truncation: {enum: [none, static, augmented], description: "the modes above f_max: none (left out), static (residual flexibility) or augmented (residual flexibility, and pseudo-modes below augmented_f_max with their own inertia)"}
      augmented_f_max: {type: number, minimum: 10, maximum: 2000, description: "with truncation augmented: pseudo-modes below it are modal co-ordinates, the rest quasi-static [Hz]; above f_max"}
      local_energy_share: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "F-rail kinetic-energy share above which a mode is local [-]"}
      fig06_f_max: {type: number, minimum: 10, maximum: 1000, description: "upper frequency of Fig. 6 [Hz]"}
      fig13_wavelengths: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "local-mode wavelengths drawn in Fig. 13 [m]"}
      table2_wavelengths: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "local-mode wavelengths listed in Table 2 [m]"}

  vehicle: {type: string, description: "the vehicle of a case without its own vehicle key (an entry of vehicles)"}
  vehicles:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    description: "what crosses the structures, by type (maglev_bridge.vehicle.registry)"
    additionalProperties:
      type: object
      required: [type]
      properties:
        type: {enum: [ems_modules, sprung_mass, moving_force], description: "ems_modules: levitation modules on gap-controlled electromagnets; sprung_mass: a passive mass on spring-dampers riding on the structure; moving_force: constant forces (no vehicle dynamics)"}
      allOf:
        - if: {properties: {type: {const: ems_modules}}}
          then:
            additionalProperties: false
            properties:
              type: {}
              levitation: {enum: [active, passive], description: "active: the gap control of eqs. (3)-(5) (default); passive: each force point's closed loop replaced by its linearisation at rest, a spring (2 F0 / c0)(kp c0 / i0 - 1) and a dashpot 2 F0 kv / i0 (vehicle.registry.passive_levitation)"}
              train: {type: object, description: "overrides of the train section (same keys)"}
              electromagnet: {type: object, description: "overrides of the electromagnet section (same keys)"}
              controller: {type: object, description: "overrides of the controller section (same keys)"}
        - if: {properties: {type: {const: sprung_mass}}}
          then:
            additionalProperties: false
            required: [mass, stiffness, damping]
            dependentRequired: {axle_spacing: [pitch_inertia], pitch_inertia: [axle_spacing], count: [spacing], spacing: [count], unsprung_mass: [contact_stiffness], contact_stiffness: [unsprung_mass], contact_damping: [unsprung_mass]}
            properties:
              type: {}
              mass: {type: number, minimum: 1, maximum: 1.0e+6, description: "sprung mass [kg]"}
              stiffness: {type: number, exclusiveMinimum: 0, maximum: 1.0e+10, description: "suspension stiffness of each contact [N/m]"}
              damping: {type: number, minimum: 0, maximum: 1.0e+8, description: "suspension damping of each contact [N s/m]"}
              axle_spacing: {type: number, exclusiveMinimum: 0, maximum: 100, description: "distance between the two contacts of a two-axle body [m] (with pitch_inertia)"}
              pitch_inertia: {type: number, exclusiveMinimum: 0, maximum: 1.0e+8, description: "pitch inertia about the centre of mass of a two-axle body [kg m^2] (with axle_spacing)"}
              count: {type: integer, minimum: 1, maximum: 100, description: "equal bodies in a row (default 1) [-]"}
              spacing: {type: number, exclusiveMinimum: 0, maximum: 100, description: "centre-to-centre distance of consecutive bodies [m] (with count; at least axle_spacing)"}
              unsprung_mass: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "mass under each contact's suspension, riding the structure on the contact spring [kg] (with contact_stiffness)"}
              contact_stiffness: {type: number, exclusiveMinimum: 0, maximum: 1.0e+11, description: "spring between each unsprung mass and the structure [N/m]"}
              contact_damping: {type: number, minimum: 0, maximum: 1.0e+8, description: "dashpot beside each contact spring [N s/m] (default 0)"}
        - if: {properties: {type: {const: moving_force}}}
          then:
            additionalProperties: false
            required: [force]
            dependentRequired: {count: [spacing], spacing: [count]}
            properties:
              type: {}
              force: {type: number, exclusiveMinimum: 0, maximum: 1.0e+8, description: "each downward force [N]"}
              count: {type: integer, minimum: 1, maximum: 1000, description: "number of equal forces (default 1) [-]"}
              spacing: {type: number, minimum: 0, maximum: 100, description: "distance between consecutive forces [m] (with count)"}

  train:
    type: object
    additionalProperties: false
    required: [n_vehicles, modules_per_vehicle, module_pitch, M_cb, M_sb, J_sb, K_b, C_b, d_s, l_s]
    properties:
      n_vehicles: {type: integer, minimum: 1, maximum: 12, description: "vehicles in the train [-]"}
      modules_per_vehicle: {type: integer, minimum: 1, maximum: 10, description: "levitation modules per vehicle [-]"}
      module_pitch: {type: number, minimum: 1, maximum: 10, description: "distance between module centres [m]"}
      M_cb: {type: number, minimum: 100, maximum: 50000, description: "car-body mass per module [kg]"}
      M_sb: {type: number, minimum: 50, maximum: 20000, description: "frame-pair mass incl. magnets [kg]"}
      J_sb: {type: number, minimum: 10, maximum: 1.0e+5, description: "frame-pair pitch inertia [kg m^2]"}
      K_b: {type: number, minimum: 1.0e+3, maximum: 1.0e+8, description: "air-spring stiffness per position (L+R) [N/m]"}
      C_b: {type: number, minimum: 0, maximum: 1.0e+6, description: "air-spring damping per position [N s/m]"}
      d_s: {type: number, minimum: 0.05, maximum: 5, description: "half distance between the air springs of a module [m]"}
      l_s: {type: number, minimum: 0.05, maximum: 3, description: "distance between force points = magnet length [m]"}

  electromagnet:
    type: object
    additionalProperties: false
    required: [turns, pole_area, c0, magnets_per_point, load_model]
    properties:
      turns: {type: number, minimum: 10, maximum: 5000, description: "coil turns per magnet [-]"}
      pole_area: {type: number, minimum: 1.0e-4, maximum: 1, description: "area of one pole face [m^2]"}
      c0: {type: number, minimum: 0.002, maximum: 0.03, description: "rated air gap [m]"}
      magnets_per_point: {type: integer, minimum: 1, maximum: 4, description: "magnets acting at one force point (left + right) [-]"}
      load_model: {enum: [spread, point], description: "spread: force uniform over the magnet, gap its mean; point: eq. (7) as printed, force and gap at the magnet centre"}

  controller:
    type: object
    additionalProperties: false
    required: [kp, kv, ka, ki, observer]
    properties:
      kp: {type: number, minimum: 0, maximum: 1.0e+6, description: "gap gain [A/m]; must exceed i0/c0"}
      kv: {type: number, minimum: 0, maximum: 1.0e+4, description: "gap-velocity gain [A s/m]"}
      ka: {type: number, minimum: 0, maximum: 10, description: "acceleration gain [A s^2/m]"}
      ki: {type: number, minimum: 0, maximum: 1.0e+6, description: "integral gain [A/(m s)]"}
      observer:
        type: object
        additionalProperties: false
        required: [omega, zeta]
        properties:
          omega: {type: number, minimum: 1, maximum: 1.0e+5, description: "observer bandwidth [rad/s]"}
          zeta: {type: number, minimum: 0.05, maximum: 5, description: "observer damping ratio [-]"}

  simulation:
    type: object
    additionalProperties: false
    required: [dt, newmark, approach, free_vibration, tolerance, max_iterations, gap_limits, shape_step,
               output_stride, memory_limit, dt_guard]
    properties:
      dt: {type: number, minimum: 1.0e-6, maximum: 0.01, description: "time step [s] (checked against simulation.dt_guard)"}
      output_stride: {type: integer, minimum: 1, maximum: 100000, description: "histories are stored every output_stride steps [-]"}
      memory_limit: {type: number, minimum: 1.0e+7, maximum: 1.0e+12, description: "largest history memory of one run [bytes]"}
      dt_guard:
        type: object
        additionalProperties: false
        required: [period_error, samples_per_cutoff, convergence_error]
        properties:
          period_error: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "Newmark period error (omega dt)^2/12 allowed at the highest kept mode and the observer bandwidth [-]"}
          samples_per_cutoff: {type: number, minimum: 2, maximum: 1000, description: "stored samples per period of the highest low-pass cut-off [-]"}
          convergence_error: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "largest Richardson error estimate of the convergence study at dt [-]"}
      newmark:
        type: object
        additionalProperties: false
        required: [beta, gamma]
        properties:
          beta: {type: number, minimum: 0, maximum: 0.5, description: "Newmark beta [-]"}
          gamma: {type: number, minimum: 0.5, maximum: 1, description: "Newmark gamma [-]"}
      approach: {type: number, minimum: 0, maximum: 100, description: "distance of the nose before the span at t = 0 [m]"}
      free_vibration: {type: number, minimum: 0, maximum: 20, description: "time simulated after the tail leaves the span [s]"}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "force-iteration tolerance, relative to f0 [-]"}
      max_iterations: {type: integer, minimum: 1, maximum: 1000, description: "force iterations allowed per step [-]"}
      gap_limits: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 0.1}, description: "gap range outside which the run stops [m]"}
      shape_step: {type: number, minimum: 1.0e-4, maximum: 0.1, description: "tabulation step of magnet-averaged mode shapes [m]"}

  cases:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z0-9]+(_[A-Za-z0-9.]+)*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [model, speed_kmh]
      properties:
        model: {type: string, description: "a model (an entry of models) or a model variant"}
        vehicle: {type: string, description: "the vehicle (an entry of vehicles; default: the config's vehicle)"}
        irregularity_seed: {type: integer, minimum: 0, description: "run on a random guideway profile with this seed"}
        speed_kmh: {type: number, minimum: 1, maximum: 600, description: "running speed [km/h]"}
        local_wavelengths: {type: array, items: {type: number, exclusiveMinimum: 0}, description: "keep only the global modes plus the local modes nearest to these wavelengths [m]"}
        f_max: {type: number, minimum: 10, maximum: 1000, description: "modal cut-off of this case, below the basis cut-off [Hz]"}
        dt: {type: number, minimum: 1.0e-6, maximum: 0.01, description: "time step of this case [s] (default simulation.dt)"}
        output_stride: {type: integer, minimum: 1, maximum: 100000, description: "store this case's histories every output_stride steps [-] (default simulation.output_stride)"}

  metrics:
    type: object
    additionalProperties: false
    required: [lowpass, spectrum_resolution, side_band_width, prominence, acc_bands, force_bands, ringing_limit]
    $defs:
      band: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1000}}
    properties:
      lowpass: {type: array, minItems: 1, maxItems: 8, uniqueItems: true, items: {type: number, minimum: 0.1, maximum: 1000}, description: "the low-pass cut-offs of the accelerations, ascending [Hz]: one result key per loaded line and cut-off (quantities: {line}_acc{cutoff}_max); must hold the paper's (catalogue.PAPER_LOWPASS, paper Figs. 9-10), which its rows and figures read"}
      spectrum_resolution: {type: number, exclusiveMinimum: 0, maximum: 1, description: "zero-padded spectral line spacing [Hz]"}
      side_band_width: {type: number, exclusiveMinimum: 0, maximum: 100, description: "width of the neighbouring bands of a peak [Hz]"}
      prominence: {type: number, minimum: 1, maximum: 100, description: "height over the neighbourhood median that makes a peak distinct [-]"}
      acc_bands: {type: object, propertyNames: {pattern: "^[a-z][a-z0-9]*$"}, additionalProperties: {$ref: "#/properties/metrics/$defs/band"}, description: "named acceleration spectrum bands [Hz]"}
      force_bands: {type: object, propertyNames: {pattern: "^[a-z][a-z0-9]*$"}, additionalProperties: {$ref: "#/properties/metrics/$defs/band"}, description: "named force spectrum bands [Hz]"}
      ringing_limit: {type: number, minimum: 0, maximum: 1, description: "largest share of a channel's peak left over the last period of its lowest band's peak at the record's end before the metrics and the paper warn that its spectrum is of a cut record [-]"}

  paper:
    type: object
    additionalProperties: false
    required: [cases, local_study_case, local_wavelengths, single_mode_cases, fig14_wavelengths]
    properties:
      cases:
        type: object
        additionalProperties: false
        required: [A, B]
        properties: {A: {type: string}, B: {type: string}}
        description: "the cases shown as model A and model B"
      local_study_case: {type: string, description: "the model-A case of Figs. 14-15"}
      rail_ends_case: {type: string, description: "model A with a continuous F-rail, against free rail ends (Fig. 11 for both; optional)"}
      euler_cases: {type: object, additionalProperties: false, required: [A, B], properties: {A: {type: string}, B: {type: string}}, description: "models A and B with Euler-Bernoulli sections, against the Timoshenko ones (optional)"}
      local_wavelengths: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "local-mode wavelengths of Figs. 14-16 [m]"}
      fig14_wavelengths: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "local-mode wavelengths drawn in Fig. 14 [m], a subset of local_wavelengths"}
      single_mode_cases: {type: object, additionalProperties: {type: string}, description: "wavelength -> case keeping that local mode only (Fig. 16)"}

  irregularity:
    type: object
    additionalProperties: false
    required: [psd, wavelengths, n_waves, approach, taper, grid_step]
    properties:
      psd:
        type: object
        additionalProperties: false
        required: [A_v, Omega_c, k]
        properties:
          A_v: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "roughness coefficient [m^2 rad/m]"}
          Omega_c: {type: number, exclusiveMinimum: 0, maximum: 10, description: "critical spatial frequency [rad/m]"}
          k: {type: number, exclusiveMinimum: 0, maximum: 10, description: "PSD coefficient [-]"}
      wavelengths: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1000}, description: "shortest and longest wavelength [m]"}
      n_waves: {type: integer, minimum: 10, maximum: 100000, description: "number of harmonic terms [-]"}
      approach: {type: number, minimum: 0, maximum: 500, description: "start distance before the span on irregular runs [m]"}
      taper: {type: number, exclusiveMinimum: 0, maximum: 100, description: "taper length of the profile [m]"}
      grid_step: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "tabulation step of the profile [m]"}

  identification:
    type: object
    additionalProperties: false
    required: [speed_kmh, unknowns, fit, prior_weight, design_per_choice, batches, refine_evaluations, seed]
    properties:
      speed_kmh: {type: number, minimum: 1, maximum: 600, description: "speed of the fitted runs [km/h]"}
      unknowns:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [key, source]
          oneOf: [{required: [range]}, {required: [choices]}]
          properties:
            key: {type: string, pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z0-9_]+)+$", description: "dotted config key, list indices as integers"}
            range: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "[min, max] in the key's unit"}
            choices: {type: array, items: {type: string}, minItems: 2, uniqueItems: true}
            source: {type: string, minLength: 3, description: "where the range comes from"}
      fit: {type: array, items: {type: string}, minItems: 1, uniqueItems: true, description: "reported ids the unknowns are fitted to (relative-tolerance rows)"}
      prior_weight: {type: number, minimum: 0, maximum: 100, description: "weight of the distance from the config's values in the objective [-]"}
      design_per_choice: {type: integer, minimum: 2, maximum: 4096, description: "Latin-hypercube samples per categorical combination [-]"}
      batches: {type: integer, minimum: 1, maximum: 256, description: "design jobs [-]"}
      refine_evaluations: {type: integer, minimum: 0, maximum: 2000, description: "Nelder-Mead evaluations [-]"}
      seed: {type: integer, minimum: 0}
      identified: {type: object, description: "unknown name -> identified value (rule identify writes results/identification/identified.yaml)"}

  uq:
    type: object
    additionalProperties: false
    required: [runs_per_scenario, batches, seed, surrogate]
    properties:
      runs_per_scenario: {type: integer, minimum: 4, maximum: 4096, description: "scrambled Sobol' points per scenario (a power of two) [-]"}
      batches: {type: integer, minimum: 1, maximum: 256, description: "UQ jobs [-]"}
      seed: {type: integer, minimum: 0}
      surrogate:
        type: object
        additionalProperties: false
        required: [max_order, bootstrap, folds]
        properties:
          max_order: {type: integer, minimum: 1, maximum: 8, description: "highest total order of the polynomial chaos; the runs per scenario must give 2 per term [-]"}
          bootstrap: {type: integer, minimum: 20, maximum: 10000, description: "bootstrap refits for the indices' intervals [-]"}
          folds: {type: integer, minimum: 2, maximum: 100, description: "held-out folds of the surrogate's validation [-]"}

  variants:
    type: object
    description: "user-defined model variants: a base model plus overrides of bridge, track, train, electromagnet, controller"
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9.]*(_[A-Za-z0-9.]+)*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [base]
      properties:
        base: {type: string, description: "the model (an entry of models) the variant modifies"}
        bridge: {type: object, description: "overrides of the bridge section (same keys)"}
        track: {type: object, description: "overrides of the track section (same keys)"}
        train: {type: object, description: "overrides of the train section (same keys)"}
        electromagnet: {type: object, description: "overrides of the electromagnet section (same keys)"}
        controller: {type: object, description: "overrides of the controller section (same keys)"}

  sweeps:
    type: object
    description: "studies of config alone: each sweeps its models x speeds (and vehicles, a parameter) into results/studies/<name>.csv and figures/study_<name>.png (rule sweep; README 'Adding a study')"
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/study_sweep"}
  studies:
    type: object
    additionalProperties: false
    description: "each an entry of maglev_bridge.catalogue.STUDIES, checked against the section of its kind ($defs study_<kind>)"
    properties: {}  # filled from the catalogue when the schema is loaded (pipeline.config)
