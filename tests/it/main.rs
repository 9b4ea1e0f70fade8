//! The integration tests, one binary with a module per topic (the file names say which), so the
//! suite links once instead of once per file. Run one topic with `cargo test --test it slip_boundary::`
//! (the window's tests need a display and the `window` feature: `tests/window_xvfb.rs`).

#[path = "../common/mod.rs"]
mod common;

/// The allocation counter the no-allocation tests read (counts per thread, so tests running beside
/// each other do not disturb one another).
#[global_allocator]
static GLOBAL: common::counting_alloc::Counting = common::counting_alloc::Counting;

mod arm_osc;
mod arm_terrain;
mod cli_run;
mod corer_alloc;
mod corer_claims;
mod corer_cli;
mod corer_coulomb;
mod corer_mount;
mod corer_params;
mod coring_verdict;
mod coupling;
mod crates;
mod determinism;
mod device;
mod divergence;
mod drag_coupling;
mod dynamics_conservation;
mod export_mjcf;
mod fields;
mod fuzz;
mod ik_placement;
mod inject;
mod input_coupling_step;
mod input_no_alloc;
mod input_program_source;
mod input_programs;
mod input_udp;
mod input_udp_drive;
mod mcap_log;
mod mechanism_limits;
mod min_mass;
mod no_alloc;
mod one_checker;
mod one_load;
mod one_road;
mod operation;
mod physics_core;
mod planar_accommodation;
mod printed_lines;
mod reach;
mod realtime_frames;
mod record_columns;
mod reliability;
mod reliability_bounds;
mod reliability_disk_full;
mod reliability_outputs;
mod reliability_signals;
mod render_alloc;
mod render_shaders;
mod render_sim_snapshots;
mod render_snapshots;
mod render_terrain;
mod render_visible;
mod replay;
mod rovers;
mod run_control;
mod save_restore;
mod scenario_errors;
mod set_flag;
mod slip_accommodation;
mod slip_boundary;
mod slip_limit;
mod soil_cli;
mod soil_errors;
mod soil_live;
mod soil_no_alloc;
mod soil_table2;
mod soil_traction;
mod stabilization;
mod study;
mod terrain_errors;
mod terrain_heightfield;
mod terrain_no_alloc;
mod terrain_soil;
mod tool_in_loop;
mod zero_gravity;
