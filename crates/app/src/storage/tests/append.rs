//! A big import's presets added, and the running scenario saved, by writes that only write:
//! the same documents as the general path, the names unique even when they changed meanwhile.

use super::*;

/// `names` as presets of the paper's scenario with `alpha` = 0.6 + i/1000.
fn numbered(names: &[&str]) -> Vec<UserPreset> {
    names
        .iter()
        .enumerate()
        .map(|(i, n)| preset(n, gains(0.6 + i as f64 / 1000.0)))
        .collect()
}

/// What an import does over frames: names claimed from the store's namer, texts derived.
fn named(s: &Store, incoming: Vec<UserPreset>) -> (Vec<UserPreset>, Vec<String>, NamesAt) {
    let (mut namer, at) = s.namer();
    let presets: Vec<UserPreset> = incoming
        .into_iter()
        .map(|p| preset(&namer.claim(&p.name), p.scenario))
        .collect();
    let texts = presets
        .iter()
        .map(|p| document::compact_text(&p.scenario))
        .collect();
    (presets, texts, at)
}

#[test]
fn an_append_of_named_presets_writes_what_adding_them_writes() {
    let m = Memory::default();
    let (mut a, _) = open(&m);
    a.add_presets(numbered(&["dup", "x"])).expect("fits");
    // Reopened: the store keeps no stored texts yet; they are derived a slice at a time.
    let stored = peek(&a, KEY).expect("written");
    let mut m2 = Memory::default();
    m2.set(KEY, &stored).expect("fits");
    let (mut b, _) = open(&m2);
    assert_eq!(b.keep_compact(0), 2);
    assert_eq!(b.keep_compact(1), 1);
    assert_eq!(b.keep_compact(5), 0);
    let incoming = numbered(&["dup", "dup", "y", "x"]);
    let (presets, texts, at) = named(&b, incoming.clone());
    let names = b.append(presets, texts, at).expect("fits");
    assert_eq!(names, ["dup (2)", "dup (3)", "y", "x (2)"]);
    a.add_presets(incoming).expect("fits");
    assert_eq!(b.saved(), a.saved());
    assert_eq!(peek(&b, KEY), peek(&a, KEY), "the same document");
}

#[test]
fn an_append_after_the_names_changed_claims_them_again() {
    let (mut s, _) = open(&Memory::default());
    s.add_presets(numbered(&["a", "b"])).expect("fits");
    let (presets, texts, at) = named(&s, numbered(&["a", "c"]));
    assert_eq!(presets[0].name, "a (2)");
    // Meanwhile the user renames "b" to "a (2)" and saves the running scenario.
    s.rename(1, "a (2)").expect("fits");
    let with_last = s.with_last(&gains(0.7), "");
    s.commit(with_last).expect("fits");
    let names = s.append(presets, texts, at).expect("fits");
    assert_eq!(names, ["a (2) (2)", "c"]);
    let all: Vec<&str> = s.saved().presets.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(all, ["a", "a (2)", "a (2) (2)", "c"]);
    // Saving the running scenario alone does not count as a change of names.
    let (presets, texts, at) = named(&s, numbered(&["d"]));
    let with_last = s.with_last(&gains(0.8), "");
    s.commit(with_last).expect("fits");
    assert_eq!(s.append(presets, texts, at).expect("fits"), ["d"]);
}

#[test]
fn an_append_that_does_not_fit_changes_nothing() {
    let (mut s, _) = open(&Memory::default());
    s.add_presets(numbered(&["mine"])).expect("fits");
    let before = peek(&s, KEY);
    let long = "n".repeat(70);
    let names: Vec<String> = (0..20_000).map(|i| format!("{long}{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let (presets, texts, at) = named(&s, numbered(&refs));
    let e = s.append(presets, texts, at).expect_err("over the limit");
    assert!(matches!(e, SaveError::TooLarge { .. }), "{e:?}");
    assert_eq!(peek(&s, KEY), before);
    assert_eq!(s.saved().presets.len(), 1);
}

#[test]
fn saving_the_running_scenario_writes_what_a_commit_of_it_writes() {
    let (mut a, _) = open(&Memory::default());
    let (mut b, _) = open(&Memory::default());
    for s in [&mut a, &mut b] {
        s.add_presets(numbered(&["x", "y", "z"])).expect("fits");
    }
    let last = gains(0.9);
    a.save_last(&last, "").expect("fits");
    let with_last = b.with_last(&last, "");
    b.commit(with_last).expect("fits");
    assert_eq!(peek(&a, KEY), peek(&b, KEY));
    assert_eq!(a.saved(), b.saved());
    assert_eq!(a.saved().last.as_ref(), Some(&last));
    // Reopened (no texts kept): the same again, through a commit.
    let mut m = Memory::default();
    m.set(KEY, &peek(&a, KEY).expect("written")).expect("fits");
    let (mut c, _) = open(&m);
    c.save_last(&gains(0.95), "").expect("fits");
    a.save_last(&gains(0.95), "").expect("fits");
    assert_eq!(peek(&c, KEY), peek(&a, KEY));
}
