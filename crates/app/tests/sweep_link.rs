//! A gain map in a share link (`sweep_link.rs`): the core's strict `sweep.*` entries among the
//! view's, written back the same; a bad map is rejected whole by name while the rest applies.

use smclab_app::view_link::{decode_link, fragment, ViewState};

const MAP: &str =
    "sweep.x=ftsmc.sigma1:10:100:32:log&sweep.y=ftsmc.sigma2:10:100:32:lin&sweep.metric=tv";

#[test]
fn a_map_rides_in_the_link_beside_the_scenario_and_the_view() {
    let (scn, rejected, view) =
        decode_link(&format!("#v=1&preset=paper&t_end=10&view.log_e=1&{MAP}"));
    assert!(rejected.is_empty(), "{rejected:?}");
    assert_eq!(scn.t_end, 10.0);
    assert!(view.log_e);
    let s = view.sweep.clone().unwrap();
    assert_eq!(
        (s.x.key, s.y.n, s.metric.to_string()),
        ("ftsmc.sigma1", 32, "tv".into())
    );
    // And it is written back the same.
    let text = fragment(&scn, &view.encode());
    let (_, _, again) = decode_link(&text);
    assert_eq!(again, view);
    assert!(ViewState::default().encode().is_empty());
}

#[test]
fn a_bad_map_is_rejected_by_name_and_the_rest_applies() {
    for (bad, key) in [
        (MAP.replace("tv", "nope"), "sweep.metric"),
        (
            MAP.replace("sweep.y=ftsmc.sigma2:10:100:32:lin&", ""),
            "sweep.y",
        ),
        (format!("{MAP}&sweep.z=1"), "sweep.z"),
        (MAP.replace(":32:log", ":0:log"), "sweep.x"),
    ] {
        let (scn, rejected, view) = decode_link(&format!("#v=1&preset=paper&t_end=5&{bad}"));
        assert_eq!(scn.t_end, 5.0, "{bad}");
        assert_eq!(view.sweep, None, "{bad}");
        assert_eq!(rejected.len(), 1, "{bad}: {rejected:?}");
        assert_eq!(rejected[0].key, key, "{bad}: {rejected:?}");
    }
}
