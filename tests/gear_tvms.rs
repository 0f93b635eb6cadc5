//! Physics checks of the mesh stiffness engine (src/gear): contact ratio, periodicity, ISO 6336-1
//! method B, crack behaviour, quadrature convergence.

use locogear::gear::{
    CrackParams, CrackProfile, GearPairParams, MIN_POINTS_PER_MESH, PairGeometry, TableParams,
    TvmsTable,
};
use std::f64::consts::PI;

/// Tian (2004) / Wu, Zuo & Parey (2008) test gear: m 3.2 mm, z 19/48, face 16 mm, E 206.8 GPa,
/// nu 0.3, 20 deg, standard addendum. The bore radii are not given there; 10 mm and 30 mm are
/// assumed (solid hubs with moderate rim ratios h_f = r_f / r_int of 2.6 and 2.4).
fn tian_wu() -> GearPairParams {
    GearPairParams {
        pinion_teeth: 19,
        gear_teeth: 48,
        module_mm: 3.2,
        face_width_mm: 16.0,
        youngs_modulus_gpa: 206.8,
        poisson_ratio: 0.3,
        pinion_bore_radius_mm: 10.0,
        gear_bore_radius_mm: 30.0,
        ..GearPairParams::default()
    }
}

fn table(ppm: usize, slices: usize) -> TableParams {
    TableParams {
        points_per_mesh: ppm,
        slices,
        ..TableParams::default()
    }
}

/// Closed-form contact ratio from the raw parameters (standard addendum ha* m, zero shift).
fn closed_form_eps(p: &GearPairParams) -> f64 {
    let (m, a0) = (p.module_mm, p.pressure_angle_deg.to_radians());
    let (r1, r2) = (
        m * p.pinion_teeth as f64 / 2.0,
        m * p.gear_teeth as f64 / 2.0,
    );
    let (rb1, rb2) = (r1 * a0.cos(), r2 * a0.cos());
    let (ra1, ra2) = (r1 + p.addendum_coeff * m, r2 + p.addendum_coeff * m);
    ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - (r1 + r2) * a0.sin())
        / (PI * m * a0.cos())
}

#[test]
fn contact_ratio_matches_the_closed_form() {
    for p in [GearPairParams::default(), tian_wu()] {
        let g = PairGeometry::new(&p).unwrap();
        let eps = closed_form_eps(&p);
        println!(
            "z {}/{}: eps = {:.5}",
            p.pinion_teeth, p.gear_teeth, g.contact_ratio
        );
        assert!(
            (g.contact_ratio - eps).abs() < 1e-12,
            "{} vs {eps}",
            g.contact_ratio
        );
    }
    // docs/model.md section 3 quotes about 1.73 for the reference gear.
    let g = PairGeometry::new(&GearPairParams::default()).unwrap();
    assert!((g.contact_ratio - 1.73).abs() < 0.01);
}

/// ISO 6336-1:2019 method B (6.3, spur gears, solid blanks, x = 0): single stiffness c' and mesh
/// stiffness c_gamma_alpha, both in N/m for the face width b.
/// q' = C1 + C2/zn1 + C3/zn2 (+ shift terms, zero here) [mm um / N] with C1..C3 = 0.04723,
/// 0.15551, 0.25791; c'_th = 1/q'; c' = c'_th C_M C_R C_B cos(beta), C_M = 0.8, C_R = 1,
/// C_B = [1 + 0.5 (1.2 - h_fP/m)] [1 - 0.02 (20 deg - alpha)]; c_gamma_alpha = c' (0.75 eps + 0.25).
fn iso_6336_b(p: &GearPairParams, eps: f64) -> (f64, f64) {
    let (z1, z2) = (p.pinion_teeth as f64, p.gear_teeth as f64);
    let q = 0.04723 + 0.15551 / z1 + 0.25791 / z2;
    let cb = (1.0 + 0.5 * (1.2 - p.dedendum_coeff)) * (1.0 - 0.02 * (20.0 - p.pressure_angle_deg));
    let c_prime = 1.0 / q * 0.8 * 1.0 * cb; // N/(mm um) per mm of face width
    let per_width = c_prime * p.face_width_mm * 1e6; // N/um -> N/m
    (per_width, per_width * (0.75 * eps + 0.25))
}

/// Single-pair stiffness (largest value in the single-contact zone, where one pair carries the
/// load: ISO's c' is the maximum stiffness of one pair) and mean mesh stiffness of the healthy table.
fn pem_single_and_mean(p: &GearPairParams) -> (f64, f64) {
    let t = TvmsTable::healthy(p, &table(256, 1)).unwrap();
    let single = t
        .points_in(t.cracked_tooth_single_contact())
        .iter()
        .map(|&i| t.values()[i])
        .fold(0.0, f64::max);
    (single, t.mean())
}

#[test]
fn tian_wu_gear_within_25_percent_of_iso_6336_method_b() {
    let p = tian_wu();
    let g = PairGeometry::new(&p).unwrap();
    let (iso_single, iso_mean) = iso_6336_b(&p, g.contact_ratio);
    let (pem_single, pem_mean) = pem_single_and_mean(&p);
    let (r_single, r_mean) = (pem_single / iso_single, pem_mean / iso_mean);
    println!("Tian/Wu gear: c' PEM/ISO = {r_single:.3}, c_gamma_alpha PEM/ISO = {r_mean:.3}");
    assert!((r_single - 1.0).abs() < 0.25, "{r_single}");
    assert!((r_mean - 1.0).abs() < 0.25, "{r_mean}");
}

/// The reference traction gear comes out softer by the potential energy method than by ISO (ratio
/// about 0.75), while the Tian/Wu gear agrees within a few percent. Why: per unit face width the PEM
/// compliance is dimensionless (module 10 mm scales out), and at the pitch point it splits as
/// Hertz 1.16, pinion tooth 2.85, gear tooth 2.20, pinion fillet 4.10, gear fillet 9.45 (sum 19.75,
/// in units of 1/(E L)). Almost half is Sainsot's fillet term of the z2 = 120 gear, evaluated at
/// theta_f = pi/z2 - land/(2 r2) = 0.025 rad and h_f = r_f/r_int = 5.3: far outside the range of
/// tooth numbers and rim ratios on which Sainsot et al. fitted L*, M*, P*, Q* (their 1/theta_f^2 and
/// h_f^2 terms extrapolate steeply), whereas ISO's q' only varies by 0.2579/z2 with the gear.
/// A pinion with z1 = 23 and a large gear on an axle-sized bore are thus where the two empirical
/// descriptions agree least; we only ask for the same order: 0.5 to 1.5 times ISO.
#[test]
fn reference_gear_same_order_as_iso_6336_method_b() {
    let p = GearPairParams::default();
    let g = PairGeometry::new(&p).unwrap();
    let (iso_single, iso_mean) = iso_6336_b(&p, g.contact_ratio);
    let (pem_single, pem_mean) = pem_single_and_mean(&p);
    let (r_single, r_mean) = (pem_single / iso_single, pem_mean / iso_mean);
    println!(
        "reference gear: c' PEM {pem_single:.4e} / ISO {iso_single:.4e} = {r_single:.3}; \
         c_gamma_alpha PEM {pem_mean:.4e} / ISO {iso_mean:.4e} = {r_mean:.3}"
    );
    for r in [r_single, r_mean] {
        assert!((0.5..=1.5).contains(&r), "{r}");
    }
}

fn cracked(depth_mm: f64, length_pct: f64, profile: CrackProfile) -> CrackParams {
    CrackParams {
        depth_mm,
        length_pct,
        profile,
        ..CrackParams::default()
    }
}

#[test]
fn healthy_table_is_exactly_periodic_with_the_mesh_period() {
    // docs/model.md section 3: the healthy table must be exactly z1-periodic.
    for p in [GearPairParams::default(), tian_wu()] {
        let t = TvmsTable::healthy(&p, &table(256, 40)).unwrap();
        let v = t.values();
        let ppm = t.points_per_mesh();
        assert_eq!(v.len(), ppm * p.pinion_teeth as usize);
        for i in 0..v.len() - ppm {
            assert_eq!(v[i].to_bits(), v[i + ppm].to_bits(), "point {i}");
        }
    }
}

#[test]
fn zero_crack_equals_healthy_bit_for_bit() {
    let p = GearPairParams::default();
    let healthy = TvmsTable::healthy(&p, &table(64, 40)).unwrap();
    for profile in [
        CrackProfile::Uniform,
        CrackProfile::Parabolic,
        CrackProfile::Linear,
    ] {
        let c = CrackParams {
            tooth: 7,
            ..cracked(0.0, 60.0, profile)
        };
        let t = TvmsTable::build(&p, &c, &table(64, 40)).unwrap();
        let same = t
            .values()
            .iter()
            .zip(healthy.values())
            .all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "{profile:?}");
    }
}

#[test]
fn only_the_cracked_tooth_engagement_differs_from_healthy() {
    let p = GearPairParams::default();
    let tp = table(128, 40);
    let healthy = TvmsTable::healthy(&p, &tp).unwrap();
    let c = CrackParams {
        tooth: 5,
        ..cracked(5.0, 70.0, CrackProfile::Parabolic)
    };
    let t = TvmsTable::build(&p, &c, &tp).unwrap();
    let inside = t.points_in(t.cracked_tooth_engagement());
    // The engagement lasts eps mesh periods.
    let expected = t.geometry().contact_ratio * tp.points_per_mesh as f64;
    assert!(
        (inside.len() as f64 - expected).abs() <= 1.0,
        "{} vs {expected}",
        inside.len()
    );
    for i in 0..t.values().len() {
        let (a, b) = (t.values()[i], healthy.values()[i]);
        if inside.contains(&i) {
            assert!(a < b, "point {i}: cracked {a} not below healthy {b}");
        } else {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "point {i} outside the engagement changed"
            );
        }
    }
}

#[test]
fn stiffness_decreases_monotonically_with_crack_depth() {
    let p = GearPairParams::default();
    let tp = table(64, 20);
    let limit = locogear::gear::crack::max_depth_mm(&PairGeometry::new(&p).unwrap(), 45.0);
    let mut prev = TvmsTable::healthy(&p, &tp).unwrap();
    for step in 1..=10 {
        let depth = limit * step as f64 / 10.5;
        let t = TvmsTable::build(&p, &cracked(depth, 100.0, CrackProfile::Uniform), &tp).unwrap();
        assert!(t.mean() < prev.mean(), "depth {depth}");
        let zone = t.cracked_tooth_single_contact();
        assert!(t.mean_over(zone) < prev.mean_over(zone), "depth {depth}");
        for (a, b) in t.values().iter().zip(prev.values()) {
            assert!(a <= b, "depth {depth}");
        }
        prev = t;
    }
}

#[test]
fn stiffness_decreases_monotonically_with_crack_length() {
    let p = tian_wu();
    let tp = table(64, 40);
    for profile in [
        CrackProfile::Uniform,
        CrackProfile::Parabolic,
        CrackProfile::Linear,
    ] {
        let mut prev = TvmsTable::healthy(&p, &tp).unwrap();
        for pct in [10.0, 25.0, 40.0, 55.0, 70.0, 85.0, 100.0] {
            let t = TvmsTable::build(&p, &cracked(2.0, pct, profile), &tp).unwrap();
            assert!(t.mean() < prev.mean(), "{profile:?} {pct}");
            for (a, b) in t.values().iter().zip(prev.values()) {
                assert!(a <= b, "{profile:?} {pct}");
            }
            prev = t;
        }
    }
}

#[test]
fn uniform_crack_on_n_slices_equals_one_slice() {
    // docs/model.md section 3: N = 1 with a uniform crack must equal the plain model; strips in parallel add
    // their widths, so any N gives the same table to rounding.
    let p = GearPairParams::default();
    let c = cracked(6.0, 100.0, CrackProfile::Uniform);
    let one = TvmsTable::build(&p, &c, &table(64, 1)).unwrap();
    for n in [2, 7, 40, 333] {
        let t = TvmsTable::build(&p, &c, &table(64, n)).unwrap();
        for (a, b) in t.values().iter().zip(one.values()) {
            assert!((a - b).abs() <= 1e-12 * b, "N = {n}: {a} vs {b}");
        }
    }
}

#[test]
fn quadrature_converges_when_the_points_are_doubled() {
    // Doubling the Gauss–Legendre points must change the mean by < 1e-6 relative, healthy and
    // cracked (the crack adds a kink inside the integration range), also on the coarsest table
    // grid allowed (the widest integration cells).
    let p = GearPairParams::default();
    for ppm in [MIN_POINTS_PER_MESH, 256] {
        for c in [
            CrackParams::default(),
            cracked(9.0, 60.0, CrackProfile::Parabolic),
        ] {
            for n in [1, 2, 4, 8] {
                let tp = |q| TableParams {
                    points_per_mesh: ppm,
                    slices: 40,
                    quadrature_points: q,
                };
                let a = TvmsTable::build(&p, &c, &tp(n)).unwrap().mean();
                let b = TvmsTable::build(&p, &c, &tp(2 * n)).unwrap().mean();
                let rel = ((a - b) / b).abs();
                println!(
                    "ppm {ppm} depth {} points {n} -> {}: {rel:.2e}",
                    c.depth_mm,
                    2 * n
                );
                if n >= TableParams::default().quadrature_points {
                    assert!(rel < 1e-6, "{rel}");
                }
            }
        }
    }
}

#[test]
fn table_matches_an_independent_single_interval_integration() {
    // The table accumulates cell integrals from the root; a 48-point rule over the whole span per
    // contact point is an independent evaluation.
    use locogear::gear::pair_stiffness::MeshModel;
    use locogear::gear::quadrature::GaussLegendre;
    let p = GearPairParams::default();
    let g = PairGeometry::new(&p).unwrap();
    let model = MeshModel::new(&g);
    let c = cracked(7.0, 100.0, CrackProfile::Uniform);
    let t = TvmsTable::build(&p, &c, &table(64, 1)).unwrap();
    let beam = c.beam(&g, 7e-3);
    let rule = GaussLegendre::new(48);
    let step = g.base_pitch_m / 64.0;
    // Point i of the cracked tooth's first mesh period in single contact: only its pair carries.
    for i in 0..64 {
        let d = i as f64 * step;
        if t.pairs_at_points()[i] != 1 {
            continue;
        }
        let direct = model.pair_stiffness(d, &beam, g.face_width_m, &rule, f64::INFINITY);
        let rel = (t.values()[i] - direct).abs() / direct;
        assert!(rel < 1e-9, "point {i}: {} vs {direct}", t.values()[i]);
    }
}

#[test]
fn lookup_is_periodic_and_interpolates_linearly() {
    let p = GearPairParams::default();
    let t = TvmsTable::build(
        &p,
        &cracked(5.0, 100.0, CrackProfile::Uniform),
        &table(64, 1),
    )
    .unwrap();
    let n = t.values().len();
    for i in [0, 1, 17, 500, n - 1] {
        let theta = t.angle(i);
        let k = t.values()[i];
        for turns in [-1000.0, -1.0, 0.0, 1.0, 3.0, 1e4] {
            let got = t.stiffness(theta + turns * 2.0 * PI);
            assert!(
                (got - k).abs() <= 1e-6 * k,
                "i {i} turns {turns}: {got} vs {k}"
            );
        }
        // Halfway to the next point: the mean of the two (linear interpolation).
        let next = t.values()[(i + 1) % n];
        let mid = t.stiffness(theta + 0.5 * (t.angle(1)));
        assert!((mid - 0.5 * (k + next)).abs() <= 1e-9 * k);
    }
    assert!(t.stiffness(f64::NAN).is_nan());
}

#[test]
fn pairs_in_contact_follow_the_contact_ratio() {
    // Over a mesh period two pairs are in contact for a fraction eps - 1 of the time.
    let p = GearPairParams::default();
    let t = TvmsTable::healthy(&p, &table(1000, 1)).unwrap();
    let eps = t.geometry().contact_ratio;
    let pairs = t.pairs_at_points();
    let doubles = pairs[..1000].iter().filter(|&&c| c == 2).count() as f64 / 1000.0;
    assert!(
        (doubles - (eps - 1.0)).abs() <= 1e-3,
        "{doubles} vs {}",
        eps - 1.0
    );
    for i in (0..pairs.len()).step_by(37) {
        assert_eq!(t.pairs_in_contact(t.angle(i)) as u8, pairs[i], "point {i}");
    }
    // Negative angles: a mesh period earlier is the same phase.
    assert_eq!(
        t.pairs_in_contact(-t.mesh_period_rad() + 1e-4),
        t.pairs_in_contact(1e-4)
    );
    let zone = t.cracked_tooth_single_contact();
    let mid = 0.5 * (zone.start_rad + zone.end_rad);
    assert_eq!(t.pairs_in_contact(mid), 1);
}

#[test]
fn every_bad_gear_input_names_its_field() {
    let d = GearPairParams::default;
    let cases: Vec<(&str, GearPairParams)> = vec![
        (
            "gear.module_mm",
            GearPairParams {
                module_mm: -1.0,
                ..d()
            },
        ),
        (
            "gear.module_mm",
            GearPairParams {
                module_mm: f64::NAN,
                ..d()
            },
        ),
        (
            "gear.face_width_mm",
            GearPairParams {
                face_width_mm: 0.0,
                ..d()
            },
        ),
        (
            "gear.youngs_modulus_gpa",
            GearPairParams {
                youngs_modulus_gpa: f64::INFINITY,
                ..d()
            },
        ),
        (
            "gear.poisson_ratio",
            GearPairParams {
                poisson_ratio: 0.5,
                ..d()
            },
        ),
        (
            "gear.pressure_angle_deg",
            GearPairParams {
                pressure_angle_deg: 0.0,
                ..d()
            },
        ),
        (
            "gear.clearance_coeff",
            GearPairParams {
                clearance_coeff: -0.1,
                ..d()
            },
        ),
        (
            "gear.dedendum_coeff",
            GearPairParams {
                dedendum_coeff: 1.4,
                ..d()
            },
        ),
        (
            "gear.fillet_radius_coeff",
            GearPairParams {
                fillet_radius_coeff: 0.6,
                ..d()
            },
        ),
        // 2 (1.25 - 0.38 (1 - sin 20)) / sin^2 20 = 17.1: 17 teeth are undercut.
        (
            "gear.pinion_teeth",
            GearPairParams {
                pinion_teeth: 17,
                ..d()
            },
        ),
        (
            "gear.pinion_teeth",
            GearPairParams {
                pinion_teeth: 0,
                ..d()
            },
        ),
        // Pointed tip: ha* = 1.8 on 36 teeth, pi/(2z) + inv(20 deg) - inv(alpha_a) = -0.0033 < 0,
        // while the undercut limit 2 (2.05 - 0.3 (1 - sin 20)) / sin^2 20 = 31.7 is met.
        (
            "gear.pinion_teeth",
            GearPairParams {
                addendum_coeff: 1.8,
                dedendum_coeff: 2.05,
                pinion_teeth: 36,
                fillet_radius_coeff: 0.3,
                ..d()
            },
        ),
        (
            "gear.pinion_bore_radius_mm",
            GearPairParams {
                pinion_bore_radius_mm: 100.0,
                ..d()
            },
        ),
        (
            "gear.gear_bore_radius_mm",
            GearPairParams {
                gear_bore_radius_mm: 0.0,
                ..d()
            },
        ),
        (
            "gear.contact_ratio",
            GearPairParams {
                addendum_coeff: 0.5,
                dedendum_coeff: 0.75,
                ..d()
            },
        ),
    ];
    for (field, p) in cases {
        let e = PairGeometry::new(&p).unwrap_err();
        println!("{e}");
        assert_eq!(e.field, field, "{e}");
    }
    let e = TvmsTable::healthy(
        &d(),
        &TableParams {
            slices: 0,
            ..TableParams::default()
        },
    )
    .unwrap_err();
    assert_eq!(e.field, "table.slices");
    let e = TvmsTable::healthy(
        &d(),
        &TableParams {
            points_per_mesh: 1,
            ..TableParams::default()
        },
    )
    .unwrap_err();
    assert_eq!(e.field, "table.points_per_mesh");
}

/// One healthy grid serves both tables of a cracked run: they equal, bit for bit, the tables
/// built on their own, and a depth-0 crack gives the healthy table.
#[test]
fn healthy_and_cracked_tables_from_one_pair_equal_the_tables_built_apart() {
    let p = GearPairParams::default();
    let tp = table(64, 8);
    let c = CrackParams {
        tooth: 3,
        ..cracked(4.0, 60.0, CrackProfile::Parabolic)
    };
    let pair = locogear::gear::CrackedPair::new(&p, &c, &tp).unwrap();
    let (healthy, cracked_table) = pair.healthy_and_cracked();
    assert_eq!(healthy, TvmsTable::healthy(&p, &tp).unwrap());
    assert_eq!(cracked_table, TvmsTable::build(&p, &c, &tp).unwrap());
    assert_eq!(pair.table(), cracked_table);
    assert!(cracked_table.mean() < healthy.mean());
    let none = locogear::gear::CrackedPair::new(&p, &CrackParams::default(), &tp).unwrap();
    let (h, k) = none.healthy_and_cracked();
    assert_eq!((&h, &k), (&healthy, &healthy));
}

/// Issue 14 item 7: the coarsest table allowed keeps the mean mesh stiffness within the stated
/// accuracy (docs on `MIN_POINTS_PER_MESH`: within 1 % of the converged table, 0.7 % at most from
/// 64 points on), healthy and with a 5 mm crack; one point fewer is refused.
#[test]
fn the_coarsest_table_allowed_keeps_the_mean_within_the_stated_accuracy() {
    let p = GearPairParams::default();
    for c in [
        CrackParams::default(),
        cracked(5.0, 100.0, CrackProfile::Uniform),
    ] {
        let converged = TvmsTable::build(&p, &c, &table(4096, 1)).unwrap().mean();
        let mut worst: f64 = 0.0;
        for n in MIN_POINTS_PER_MESH..=MIN_POINTS_PER_MESH + 16 {
            let mean = TvmsTable::build(&p, &c, &table(n, 1)).unwrap().mean();
            let rel = ((mean - converged) / converged).abs();
            println!("depth {} mm, {n} points: {:.3} %", c.depth_mm, 100.0 * rel);
            worst = worst.max(rel);
        }
        assert!(
            worst < 0.007,
            "depth {} mm: {:.3} %",
            c.depth_mm,
            100.0 * worst
        );
        // 7 points, which moved the mean by 6 % (issue 14's report), are refused.
        let coarse = TvmsTable::build(&p, &c, &table(7, 1));
        assert!(coarse.is_err(), "7 points accepted");
    }
    let e = TvmsTable::healthy(&p, &table(MIN_POINTS_PER_MESH - 1, 1)).unwrap_err();
    assert_eq!(e.field, "table.points_per_mesh");
    assert!(e.to_string().contains("[64, 100000]"), "{e}");
}
