//! `Vehicle::derivatives` as an executive over named stages: air data -> controls (mixer, radius
//! clamp) -> main rotor -> wash (interference) -> airframe components (fuselage, empennage, tail
//! rotor), each returning its loads about the c.g. -> sum -> rigid body -> drive train -> state
//! derivative and outputs. Each stage is a method taking the results of the stages before it;
//! all of them live on the stack (no allocation). The loads are summed in one place, in one
//! order ([`ComponentLoads::aerodynamic`]): a floating-point sum depends on its order.

use nalgebra::Matrix3;

use super::{AccelEstimate, Controls, Environment, LoadBreakdown, RotorModel, Vehicle};
use super::{VehicleOutputs, VehicleState};
use crate::atmosphere::{isa, AirState};
use crate::empennage::Empennage;
use crate::engine::EngineState;
use crate::interference::WashState;
use crate::loads::{Loads, Vec3};
use crate::mixer::PitchControls;
use crate::rigid_body::BodyState;
use crate::rotor::{RotorInputs, RotorOutput};
use crate::state::inflow;
use crate::tail_rotor::{TailRotor, TailRotorOutput};
use crate::units::{DEG_TO_RAD, G0_M_PER_S2, KT_TO_M_PER_S};

/// Air data at the c.g.: the atmosphere at the current altitude, the air-relative velocity and
/// the body rates every component's local velocity is built from.
pub(super) struct AirData {
    /// Altitude `Environment::altitude_m - down_m`, m.
    pub altitude_m: f64,
    /// ISA (plus the offset) at that altitude.
    pub air: AirState,
    /// Direction cosines NED to body.
    pub c_nb: Matrix3<f64>,
    /// Body angular velocity (p, q, r), rad/s.
    pub omega_body_rad_per_s: Vec3,
    /// Air-relative velocity of the c.g. (body velocity less the wind), body axes, m/s.
    pub v_air_body_m_per_s: Vec3,
}

impl AirData {
    /// True airspeed at the c.g., m/s.
    fn airspeed_m_per_s(&self) -> f64 {
        self.v_air_body_m_per_s.norm()
    }
}

/// What the pilot's controls set: blade pitch through the mixer, the radius through its clamp.
pub(super) struct ControlSetting {
    /// Main- and tail-rotor blade pitch.
    pub pitch: PitchControls,
    /// Radius R_span after [`Vehicle::clamp_radius`], m.
    pub radius_m: f64,
    /// Its rate after the clamp, m/s.
    pub radius_dot_m_per_s: f64,
    /// The radius input was clamped.
    pub radius_clamped: bool,
}

/// The main rotor's evaluation and its hub loads about the c.g.
struct MainRotorStage {
    out: RotorOutput,
    loads: Loads,
}

/// The stabilator's scheduled incidence and the stabilator and fin loads about the c.g.
struct EmpennageStage {
    incidence_deg: f64,
    stabilator: Loads,
    fin: Loads,
}

/// The tail rotor's evaluation and its loads about the c.g.
struct TailRotorStage {
    out: TailRotorOutput,
    loads: Loads,
}

/// Every component's loads about the c.g., body axes (a switched-off component's are zero).
struct ComponentLoads {
    main_rotor: Loads,
    tail_rotor: Loads,
    fuselage: Loads,
    stabilator: Loads,
    fin: Loads,
}

impl ComponentLoads {
    /// The aerodynamic (and rotor inertial) sum, in this one order.
    fn aerodynamic(&self) -> Loads {
        self.main_rotor + self.tail_rotor + self.fuselage + self.stabilator + self.fin
    }
}

/// The rigid body's derivative under the summed loads.
struct RigidBodyStage {
    body_dot: BodyState,
    /// Specific force at the c.g., body axes, m/s^2.
    specific_force_body_m_per_s2: Vec3,
    /// Airframe mass (gross less the blades at the current radius), kg.
    airframe_mass_kg: f64,
    /// Gravity on the airframe, body axes, N.
    gravity_force_n: Vec3,
}

/// The drive train: the torque it demands and the engine's derivative.
struct DriveTrainStage {
    load_torque_nm: f64,
    engine_dot: EngineState,
}

impl<R: RotorModel> Vehicle<R> {
    /// Pure: dx/dt and the outputs at (x, u). No interior mutability, no allocation.
    #[must_use]
    pub fn derivatives(
        &self,
        x: &VehicleState,
        u: &Controls,
        env: &Environment,
        acc: &AccelEstimate,
    ) -> (VehicleState, VehicleOutputs) {
        let air = self.air_data(&x.body, env);
        let setting = self.control_setting(u);
        let rotor = self.main_rotor_stage(x, acc, &air, &setting);
        let wash = self.wash(&rotor.out);
        let fuselage = self.fuselage_loads(&air, &wash);
        let empennage = self.empennage_stage(&air, &wash, u, &x.body, acc);
        let tail_rotor = self.tail_rotor_stage(&air, &wash, x, &setting.pitch);
        let loads = ComponentLoads {
            main_rotor: rotor.loads,
            tail_rotor: tail_rotor.loads,
            fuselage,
            stabilator: empennage.stabilator,
            fin: empennage.fin,
        };
        let body = self.rigid_body_stage(&x.body, &air, &loads, setting.radius_m);
        let drive = self.drive_train_stage(x, u, &setting, &rotor.out, &tail_rotor.out);
        let dx = VehicleState {
            body: body.body_dot,
            rotor: crate::rotor::RotorState {
                // The azimuth turns at the rotor speed, with or without the rotor's evaluation.
                psi: x.engine.omega_rad_per_s,
                ..rotor.out.state_dot
            },
            engine: drive.engine_dot,
        };
        let out = Outputs {
            x,
            air: &air,
            setting: &setting,
            rotor: &rotor.out,
            wash: &wash,
            tail_rotor: &tail_rotor.out,
            incidence_deg: empennage.incidence_deg,
            loads: &loads,
            body: &body,
            drive: &drive,
        };
        (dx, self.outputs(&out))
    }

    /// Air data at the c.g. from the body state and the environment.
    pub(super) fn air_data(&self, b: &BodyState, env: &Environment) -> AirData {
        let altitude_m = env.altitude_m - b.down_m;
        let c_nb = b.ned_to_body();
        AirData {
            altitude_m,
            air: isa(altitude_m, env.temperature_offset_k),
            c_nb,
            omega_body_rad_per_s: b.omega_body_rad_per_s(),
            v_air_body_m_per_s: b.velocity_body_m_per_s() - c_nb * env.wind_ned_m_per_s,
        }
    }

    /// Blade pitch from the sticks and the clamped radius.
    pub(super) fn control_setting(&self, u: &Controls) -> ControlSetting {
        let (radius_m, radius_dot_m_per_s, radius_clamped) =
            self.clamp_radius(u.radius_m, u.radius_dot_m_per_s);
        ControlSetting {
            pitch: self.mixer.pitch(&u.sticks),
            radius_m,
            radius_dot_m_per_s,
            radius_clamped,
        }
    }

    /// The main rotor's inputs: the hub's velocity and acceleration from the air data and the
    /// acceleration estimate (one definition for the simulation and for
    /// [`Vehicle::main_rotor_inputs`]).
    pub(super) fn rotor_inputs(
        &self,
        x: &VehicleState,
        acc: &AccelEstimate,
        air: &AirData,
        setting: &ControlSetting,
    ) -> RotorInputs {
        let r_hub = self.r_hub_m;
        let omega_b = air.omega_body_rad_per_s;
        RotorInputs {
            hub_velocity_body_m_per_s: air.v_air_body_m_per_s + omega_b.cross(&r_hub),
            omega_body_rad_per_s: omega_b,
            omega_dot_body_rad_per_s2: acc.omega_dot_body_rad_per_s2,
            hub_specific_force_body_m_per_s2: acc.specific_force_body_m_per_s2
                + acc.omega_dot_body_rad_per_s2.cross(&r_hub)
                + omega_b.cross(&omega_b.cross(&r_hub)),
            theta0_rad: setting.pitch.theta0_rad,
            theta1s_rad: setting.pitch.theta1s_rad,
            theta1c_rad: setting.pitch.theta1c_rad,
            omega_rad_per_s: x.engine.omega_rad_per_s,
            omega_dot_rad_per_s2: acc.rotor_omega_dot_rad_per_s2,
            radius_m: setting.radius_m,
            radius_dot_m_per_s: setting.radius_dot_m_per_s,
            rho_kg_per_m3: air.air.density_kg_per_m3,
            speed_of_sound_m_per_s: air.air.speed_of_sound_m_per_s,
        }
    }

    /// The main rotor: its evaluation and hub loads about the c.g. (switched off: not
    /// evaluated, no loads, no wash).
    fn main_rotor_stage(
        &self,
        x: &VehicleState,
        acc: &AccelEstimate,
        air: &AirData,
        setting: &ControlSetting,
    ) -> MainRotorStage {
        if !self.config.components.main_rotor {
            return MainRotorStage {
                out: RotorOutput::default(),
                loads: Loads::default(),
            };
        }
        let out = self
            .rotor
            .evaluate(&x.rotor, &self.rotor_inputs(x, acc, air, setting));
        MainRotorStage {
            loads: out.hub_loads_body.applied_at(self.r_hub_m),
            out,
        }
    }

    /// The main-rotor wash on the airframe (interference factors at the fuselage and the
    /// stabilator).
    fn wash(&self, rotor: &RotorOutput) -> WashState {
        self.interference.wash(
            rotor.wake_skew_rad,
            rotor.beta1c_rad,
            if self.config.components.main_rotor {
                rotor.induced_velocity_m_per_s
            } else {
                0.0
            },
        )
    }

    /// Fuselage loads about the c.g., in the main-rotor wash.
    fn fuselage_loads(&self, air: &AirData, wash: &WashState) -> Loads {
        let out = self.fuselage.evaluate(
            air.v_air_body_m_per_s
                + air.omega_body_rad_per_s.cross(&self.r_fuselage_m)
                + wash
                    .fuselage
                    .velocity_increment_m_per_s(wash.induced_velocity_m_per_s),
            air.air.density_kg_per_m3,
        );
        if self.config.components.fuselage {
            out.loads_at_reference.applied_at(self.r_fuselage_m)
        } else {
            Loads::default()
        }
    }

    /// The stabilator at its scheduled incidence and the fin: loads about the c.g.
    fn empennage_stage(
        &self,
        air: &AirData,
        wash: &WashState,
        u: &Controls,
        b: &BodyState,
        acc: &AccelEstimate,
    ) -> EmpennageStage {
        let rho = air.air.density_kg_per_m3;
        let veq_kt = air.airspeed_m_per_s()
            * (rho / crate::atmosphere::rho_sea_level_kg_per_m3()).sqrt()
            / KT_TO_M_PER_S;
        let incidence_deg = self.empennage.schedule.incidence_deg(
            veq_kt,
            u.sticks.collective,
            b.q / DEG_TO_RAD,
            acc.specific_force_body_m_per_s2.y / G0_M_PER_S2,
        );
        let out = self.empennage.evaluate(
            &self.interference,
            air.v_air_body_m_per_s,
            air.omega_body_rad_per_s,
            self.r_stabilator_m,
            self.r_fin_m,
            wash,
            incidence_deg,
            rho,
        );
        let (stabilator, fin) = if self.config.components.empennage {
            Empennage::loads_about_cg(&out, self.r_stabilator_m, self.r_fin_m)
        } else {
            (Loads::default(), Loads::default())
        };
        EmpennageStage {
            incidence_deg,
            stabilator,
            fin,
        }
    }

    /// The tail rotor in the fin's flow field, geared to the main rotor: loads about the c.g.
    fn tail_rotor_stage(
        &self,
        air: &AirData,
        wash: &WashState,
        x: &VehicleState,
        pitch: &PitchControls,
    ) -> TailRotorStage {
        let out = if self.config.components.tail_rotor {
            let v_tr = TailRotor::inflow_velocity_m_per_s(
                &self.interference,
                wash,
                air.v_air_body_m_per_s,
                air.omega_body_rad_per_s,
                self.r_tail_rotor_m,
            );
            self.tail_rotor.evaluate(
                v_tr,
                x.engine.omega_rad_per_s * self.tail_rotor.gear_ratio,
                pitch.theta0_tr_rad,
                air.air.density_kg_per_m3,
                air.airspeed_m_per_s(),
            )
        } else {
            TailRotorOutput::default()
        };
        TailRotorStage {
            loads: out.loads_at_hub.applied_at(self.r_tail_rotor_m),
            out,
        }
    }

    /// The airframe (blades excluded: their loads are in the hub loads) under the summed loads
    /// and its weight.
    fn rigid_body_stage(
        &self,
        b: &BodyState,
        air: &AirData,
        loads: &ComponentLoads,
        radius_m: f64,
    ) -> RigidBodyStage {
        let airframe_mass_kg = self.airframe_mass_kg(radius_m);
        let mut body = self.airframe;
        body.mass_kg = airframe_mass_kg;
        let (body_dot, specific_force_body_m_per_s2) =
            body.derivatives(b, &loads.aerodynamic(), G0_M_PER_S2);
        RigidBodyStage {
            body_dot,
            specific_force_body_m_per_s2,
            airframe_mass_kg,
            gravity_force_n: air.c_nb * Vec3::new(0.0, 0.0, airframe_mass_kg * G0_M_PER_S2),
        }
    }

    /// The drive train: main- and tail-rotor torque and the accessories against the engines,
    /// with the inertia of the rotor at its span and its rate of change while morphing.
    fn drive_train_stage(
        &self,
        x: &VehicleState,
        u: &Controls,
        setting: &ControlSetting,
        rotor: &RotorOutput,
        tail_rotor: &TailRotorOutput,
    ) -> DriveTrainStage {
        let omega_rotor = x.engine.omega_rad_per_s;
        let load_torque_nm = rotor.torque_nm
            + self.tail_rotor.gear_ratio * tail_rotor.torque_nm
            + self.config.accessory_power_w / omega_rotor.max(1.0);
        let engine_dot = if self.config.components.engine {
            self.engine.derivatives(
                &x.engine,
                u.sticks.throttle,
                load_torque_nm,
                self.drive_inertia_kg_m2(setting.radius_m),
                self.rotor
                    .polar_inertia_rate_kg_m2_per_s(setting.radius_m, setting.radius_dot_m_per_s),
            )
        } else {
            EngineState::default()
        };
        DriveTrainStage {
            load_torque_nm,
            engine_dot,
        }
    }

    /// Everything a user or a controller reads, from the stages' results.
    fn outputs(&self, s: &Outputs<'_>) -> VehicleOutputs {
        let (x, b, rotor, tr) = (s.x, &s.x.body, s.rotor, s.tail_rotor);
        let v_air = s.air.v_air_body_m_per_s;
        let airspeed = s.air.airspeed_m_per_s();
        let omega_rotor = x.engine.omega_rad_per_s;
        let v_ned = s.air.c_nb.transpose() * b.velocity_body_m_per_s();
        let (sp, cp) = b.psi.sin_cos();
        let flap_stop_hit = rotor.flap_stop_hit
            || x.rotor.beta.iter().any(|&beta| {
                beta >= self.layout.flap_stop_up_rad || beta <= self.layout.flap_stop_down_rad
            });
        let gravity = Loads {
            force_n: s.body.gravity_force_n,
            moment_nm: Vec3::zeros(),
        };
        let specific_force = s.body.specific_force_body_m_per_s2;
        let bd = &s.body.body_dot;
        let pitch = &s.setting.pitch;
        VehicleOutputs {
            thrust_n: rotor.thrust_n,
            torque_nm: rotor.torque_nm,
            power_induced_w: rotor.power_induced_w,
            power_profile_w: rotor.power_profile_w,
            power_total_w: rotor.power_total_w,
            ct: rotor.ct,
            radius_m: s.setting.radius_m,
            radius_dot_m_per_s: s.setting.radius_dot_m_per_s,
            wake_skew_rad: rotor.wake_skew_rad,
            induced_velocity_m_per_s: s.wash.induced_velocity_m_per_s,
            tail_rotor_thrust_n: tr.thrust_n,
            tail_rotor_torque_nm: tr.torque_nm,
            tail_rotor_power_w: tr.power_w,
            tail_rotor_blade_pitch_rad: tr.theta_rad,
            theta0_rad: pitch.theta0_rad,
            theta1s_rad: pitch.theta1s_rad,
            theta1c_rad: pitch.theta1c_rad,
            theta0_tr_rad: pitch.theta0_tr_rad,
            stabilator_incidence_rad: s.incidence_deg * DEG_TO_RAD,
            beta0_rad: rotor.beta0_rad,
            beta1s_rad: rotor.beta1s_rad,
            beta1c_rad: rotor.beta1c_rad,
            betad_rad: rotor.betad_rad,
            beta0_dot_rad_per_s: rotor.beta0_dot,
            beta1s_dot_rad_per_s: rotor.beta1s_dot,
            beta1c_dot_rad_per_s: rotor.beta1c_dot,
            betad_dot_rad_per_s: rotor.betad_dot,
            lambda0: x.rotor.lambda[inflow::LAMBDA0],
            lambda1s: x.rotor.lambda[inflow::LAMBDA1S],
            lambda1c: x.rotor.lambda[inflow::LAMBDA1C],
            airspeed_m_per_s: airspeed,
            alpha_rad: v_air.z.atan2(v_air.x),
            beta_rad: if airspeed > 1e-9 {
                (v_air.y / airspeed).asin()
            } else {
                0.0
            },
            density_kg_per_m3: s.air.air.density_kg_per_m3,
            load_factor: -specific_force.z / G0_M_PER_S2,
            ground_speed_longitudinal_m_per_s: v_ned.x * cp + v_ned.y * sp,
            ground_speed_lateral_m_per_s: -v_ned.x * sp + v_ned.y * cp,
            vertical_speed_up_m_per_s: -v_ned.z,
            altitude_m: s.air.altitude_m,
            specific_force_body_m_per_s2: specific_force,
            omega_dot_body_rad_per_s2: Vec3::new(bd.p, bd.q, bd.r),
            rotor_speed_rad_per_s: omega_rotor,
            rotor_speed_dot_rad_per_s2: s.drive.engine_dot.omega_rad_per_s,
            engine_torque_nm: x.engine.engine_torque_nm,
            engine_power_w: x.engine.engine_torque_nm * omega_rotor,
            fuel_flow_kg_per_s: x.engine.fuel_flow_kg_per_s,
            load_torque_nm: s.drive.load_torque_nm,
            airframe_mass_kg: s.body.airframe_mass_kg,
            loads: LoadBreakdown {
                main_rotor: s.loads.main_rotor,
                tail_rotor: s.loads.tail_rotor,
                fuselage: s.loads.fuselage,
                stabilator: s.loads.stabilator,
                fin: s.loads.fin,
                gravity,
                total: s.loads.aerodynamic() + gravity,
            },
            radius_clamped: s.setting.radius_clamped,
            flap_stop_hit,
        }
    }
}

/// The stages' results the outputs are read from.
struct Outputs<'a> {
    x: &'a VehicleState,
    air: &'a AirData,
    setting: &'a ControlSetting,
    rotor: &'a RotorOutput,
    wash: &'a WashState,
    tail_rotor: &'a TailRotorOutput,
    incidence_deg: f64,
    loads: &'a ComponentLoads,
    body: &'a RigidBodyStage,
    drive: &'a DriveTrainStage,
}
