"""Grouped PPO learner: equivalence to separate learners, GAE, buffer, init, losses."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch as th
from torch.distributions import Normal, kl_divergence

from worker.agents.grouped import (
    GroupedPPO,
    GroupedRunningMeanStd,
    PPOSettings,
    adapt_kl_coeff,
    clipped_value_error,
    gaussian_entropy,
    gaussian_kl,
    gaussian_log_prob,
    loss_inputs,
    ppo_terms,
)

OBS, ACT = 5, 2
SMALL = PPOSettings(lr=1e-2, n_epochs=3, minibatch_size=16, hidden=(16, 16))


def _learner(g: int, settings: PPOSettings = SMALL, n_envs: int = 2, cap: int = 40) -> GroupedPPO:
    return GroupedPPO(g, OBS, ACT, n_envs, cap, settings, seed=0)


def _rollout(
    learner: GroupedPPO, steps: int, seed: int = 1, reward_scale: np.ndarray | None = None
) -> dict[str, np.ndarray]:
    """Act with the learner's policy in a fake env; record everything the buffer got."""
    rng = np.random.default_rng(seed)
    th.manual_seed(seed)
    buf = learner.rollout_buffer
    e, g = buf.n_envs, learner.n_groups
    scale = np.ones(g) if reward_scale is None else reward_scale
    envs = np.arange(e)
    rec: dict[str, list[np.ndarray]] = {k: [] for k in ("obs", "act", "val", "logp", "rew")}
    start = np.ones(e, dtype=bool)
    done_rec, start_rec = [], []
    for _ in range(steps):
        obs = (rng.normal(size=(e, g, OBS)) * (1 + np.arange(g))[:, None]).astype(np.float32)
        with th.no_grad():
            act, val, logp = learner.policy(th.as_tensor(obs))
        rew = rng.normal(size=(e, g)) * scale
        done = rng.random(e) < 0.15
        buf.add(envs, obs, act.numpy(), val.numpy(), logp.numpy(), start)
        buf.set_outcome(envs, rew, done)
        for k, v in zip(rec, (obs, act.numpy(), val.numpy(), logp.numpy(), rew), strict=True):
            rec[k].append(v)
        done_rec.append(done)
        start_rec.append(start)
        start = done
    # A pending transition at the end: discarded by GAE, its value is the bootstrap.
    last_obs = rng.normal(size=(e, g, OBS)).astype(np.float32)
    with th.no_grad():
        act, val, logp = learner.policy(th.as_tensor(last_obs))
    buf.add(envs, last_obs, act.numpy(), val.numpy(), logp.numpy(), start)
    out = {k: np.stack(v) for k, v in rec.items()}
    out.update(done=np.stack(done_rec), start=np.stack(start_rec), last_val=val.numpy())
    return out


def _feed(learner: GroupedPPO, data: dict[str, np.ndarray], group: int) -> None:
    """Give a G = 1 learner group ``group``'s slice of recorded data."""
    buf = learner.rollout_buffer
    envs = np.arange(buf.n_envs)
    sl = slice(group, group + 1)
    for t in range(data["obs"].shape[0]):
        buf.add(
            envs,
            data["obs"][t][:, sl],
            data["act"][t][:, sl],
            data["val"][t][:, sl],
            data["logp"][t][:, sl],
            data["start"][t],
        )
        buf.set_outcome(envs, data["rew"][t][:, sl], data["done"][t])
    buf.compute_returns_and_advantage(data["last_val"][:, sl], np.zeros(buf.n_envs, dtype=bool))


VARIANTS = {
    "rllib_defaults": SMALL,
    "free_std_no_vf_clip_raw_adv": dataclasses.replace(
        SMALL,
        state_dependent_std=False,
        vf_clip=None,
        normalize_advantage=False,
        ent_coef=0.01,
        glorot_init=False,
    ),
}


@pytest.mark.parametrize("name", VARIANTS)
def test_grouped_equals_separate_learners(name: str) -> None:
    """THE key test: G = 3 in one network == 3 separate G = 1 learners, after one train()."""
    settings = VARIANTS[name]
    grouped = _learner(3, settings)
    data = _rollout(grouped, steps=30, reward_scale=np.array([0.01, 1.0, 30.0]))
    grouped.rollout_buffer.compute_returns_and_advantage(data["last_val"], np.zeros(2, dtype=bool))
    singles = []
    for g in range(3):
        single = _learner(1, settings)
        single.policy.load_group_state(0, grouped.policy.group_state(g))
        _feed(single, data, g)
        singles.append(single)
    np.testing.assert_allclose(
        np.concatenate([s.rollout_buffer.training_batch().advantages.numpy() for s in singles], 1),
        grouped.rollout_buffer.training_batch().advantages.numpy(),
        atol=1e-6,
    )

    stats = grouped.train()
    single_stats = [s.train() for s in singles]

    for g, single in enumerate(singles):
        own = grouped.policy.state_dict()
        for key, value in single.policy.state_dict().items():
            np.testing.assert_allclose(own[key][g : g + 1].numpy(), value.numpy(), atol=1e-6)
        np.testing.assert_allclose(grouped.kl_coeff[g], single.kl_coeff[0], atol=1e-12)
        for key, value in stats.items():
            assert value.shape == (3,)
            np.testing.assert_allclose(value[g], single_stats[g][key][0], atol=1e-6, err_msg=key)
        assert not np.allclose(own["actor.head.weight"][g], 0.0)
    assert set(stats) == {
        "policy_loss",
        "value_loss",
        "kl",
        "entropy",
        "kl_coeff",
        "clip_fraction",
        "explained_variance",
        "grad_norm",
    }
    np.testing.assert_array_equal(stats["kl_coeff"], settings.kl_coeff)


def test_gae_two_time_scales() -> None:
    """High level decides at env steps 0, 5, 10 (episode ends after step 11); low level per step."""
    s = PPOSettings(gamma=0.5, gae_lambda=0.5)
    low = GroupedPPO(1, OBS, ACT, 1, 20, s, seed=0).rollout_buffer
    high = GroupedPPO(1, OBS, ACT, 1, 5, s, seed=0).rollout_buffer
    env = np.array([0])
    obs, act = np.zeros((1, 1, OBS)), np.zeros((1, 1, ACT))
    one = np.ones((1, 1))
    hl_values, hl_rewards = [1.0, 2.0, 3.0], [0.5, 1.0, 2.0]
    for t in range(12):
        if t % 5 == 0:  # high-level decision
            high.add(env, obs, act, [[hl_values[t // 5]]], one, np.array([t == 0]))
        low.add(env, obs, act, one, one, np.array([t == 0]))  # V = 1, reward 1
        low.set_outcome(env, one, np.array([t == 11]))
        if t in (4, 9, 11):  # window end, or episode end after step 11
            high.set_outcome(env, [[hl_rewards[t // 5]]], np.array([t == 11]))
    # Next episode starts: both levels open a transition that stays pending (discarded).
    high.add(env, obs, act, one, one, np.array([True]))
    low.add(env, obs, act, one, one, np.array([True]))
    assert (high.size(), low.size()) == (3, 12)
    for buf in (high, low):
        buf.compute_returns_and_advantage(np.full((1, 1), 100.0), np.array([True]))

    # High level, gamma and lambda per decision (not per physics step):
    # d2 = 2 - 3 = -1;          A2 = -1
    # d1 = 1 + 0.5 * 3 - 2 = 0.5; A1 = 0.5 + 0.25 * (-1) = 0.25
    # d0 = 0.5 + 0.5 * 2 - 1 = 0.5; A0 = 0.5 + 0.25 * 0.25 = 0.5625
    np.testing.assert_allclose(high.advantages[:3, 0, 0], [0.5625, 0.25, -1.0])
    np.testing.assert_allclose(high.returns[:3, 0, 0], [1.5625, 2.25, 2.0])
    # Low level: d11 = 1 - 1 = 0 (terminal), d_t = 1 + 0.5 - 1 = 0.5 before it;
    # A_t = d_t + 0.25 A_{t+1}.
    expected_low = [
        0.666666508,  # t = 0: 2/3 (1 - 0.25^11)
        0.666666031,
        0.666664124,
        0.666656494,
        0.666625977,
        0.666503906,
        0.666015625,
        0.6640625,
        0.65625,
        0.625,  # t = 9: 0.5 + 0.25 * 0.5
        0.5,  # t = 10: 0.5 + 0.25 * 0
        0.0,  # t = 11: terminal, no bootstrap
    ]
    np.testing.assert_allclose(low.advantages[:12, 0, 0], expected_low, atol=1e-6)
    np.testing.assert_allclose(low.returns[:12, 0, 0], np.array(expected_low) + 1.0, atol=1e-6)


def test_asynchronous_envs_pending_and_bootstrap() -> None:
    """Two envs, decisions at different times; gamma 0.5, lambda 1, V = 0 except the bootstrap."""
    s = PPOSettings(gamma=0.5, gae_lambda=1.0)
    buf = GroupedPPO(2, OBS, ACT, 2, 10, s, seed=0).rollout_buffer
    zeros_v = np.zeros((1, 2))

    def add(env: int, mark: float, start: bool) -> None:
        obs = np.full((1, 2, OBS), mark)
        buf.add(np.array([env]), obs, np.zeros((1, 2, ACT)), zeros_v, zeros_v, np.array([start]))

    def close(env: int, reward: float, done: bool) -> None:
        # group 1 gets twice the reward of group 0
        buf.set_outcome(np.array([env]), np.array([[reward, 2 * reward]]), np.array([done]))

    # env 0: r 1, 1 (done) | new episode: r 2, 2, then pending. env 1: r 1, 1, 3 (done).
    add(0, 0.0, True)
    add(1, 10.0, True)
    close(1, 1.0, False)
    add(1, 11.0, False)
    close(0, 1.0, False)
    add(0, 1.0, False)
    close(0, 1.0, True)
    add(0, 2.0, True)
    close(1, 1.0, False)
    add(1, 12.0, False)
    close(0, 2.0, False)
    add(0, 3.0, False)
    close(1, 3.0, True)
    close(0, 2.0, False)
    add(0, 99.0, False)  # pending: discarded
    with pytest.raises(RuntimeError):
        add(0, 98.0, False)  # one pending transition per env at most
    assert buf.size() == 7
    np.testing.assert_array_equal(buf.closed_counts(), [4, 3])

    last_values = np.array([[4.0, 4.0], [100.0, 100.0]])  # env 1's is never used: it is done
    buf.compute_returns_and_advantage(last_values, np.array([False, False]))
    # env 0: A3 = 2 + 0.5 * 4 = 4, A2 = 2 + 0.5 * 4 = 4 | A1 = 1, A0 = 1 + 0.5 = 1.5
    np.testing.assert_allclose(buf.advantages[:4, 0, 0], [1.5, 1.0, 4.0, 4.0])
    np.testing.assert_allclose(buf.advantages[:4, 0, 1], [3.0, 2.0, 7.0, 6.0])
    # env 1: A2 = 3, A1 = 1 + 1.5 = 2.5, A0 = 1 + 1.25 = 2.25
    np.testing.assert_allclose(buf.advantages[:3, 1, 0], [2.25, 2.5, 3.0])
    np.testing.assert_allclose(buf.advantages[:3, 1, 1], [4.5, 5.0, 6.0])

    # Bootstrap suppressed when the caller says the next observation starts an episode.
    buf.compute_returns_and_advantage(last_values, np.array([True, False]))
    np.testing.assert_allclose(buf.advantages[:4, 0, 0], [1.5, 1.0, 3.0, 2.0])

    marks = np.concatenate([b.observations[:, 0, 0].numpy() for b in buf.get(3)])
    assert sorted(marks.tolist()) == [0.0, 1.0, 2.0, 3.0, 10.0, 11.0, 12.0]
    batch = buf.training_batch()
    assert batch.observations.shape == (7, 2, OBS)
    np.testing.assert_allclose(batch.returns.numpy(), batch.advantages.numpy())


def test_frozen_group_is_bit_identical() -> None:
    learner = _learner(3)
    data = _rollout(learner, steps=20)
    learner.rollout_buffer.compute_returns_and_advantage(data["last_val"], np.zeros(2, bool))
    learner.train()  # Adam now has moments for every group
    before = {k: v.clone() for k, v in learner.policy.state_dict().items()}
    moments = {
        id(p): {k: v.clone() for k, v in learner.policy.optimizer.state[p].items()}
        for p in learner.policy.parameters()
    }
    kl_before = learner.kl_coeff.copy()
    learner.trainable[:] = [True, False, True]
    learner.train()
    after = learner.policy.state_dict()
    for key, value in before.items():
        assert th.equal(after[key][1], value[1]), key
    for g in (0, 2):
        assert not th.equal(after["actor.body.0.weight"][g], before["actor.body.0.weight"][g])
    for p in learner.policy.parameters():
        for k, v in learner.policy.optimizer.state[p].items():
            if k != "step":
                assert th.equal(v[1], moments[id(p)][k][1])
    assert learner.kl_coeff[1] == kl_before[1]

    learner.trainable[:] = False
    stats = learner.train()
    assert all(th.equal(learner.policy.state_dict()[k], v) for k, v in after.items())
    assert np.isnan(stats["policy_loss"]).all()


def test_normaliser_matches_numpy_and_freezes() -> None:
    rng = np.random.default_rng(3)
    rms = GroupedRunningMeanStd(2, 3)
    batches = [
        rng.normal(loc=2.0, scale=s, size=(n, 2, 3)) for n, s in ((1, 1.0), (7, 3.0), (50, 0.5))
    ]
    for b in batches:
        rms.update(b)
    every = np.concatenate(batches)
    np.testing.assert_allclose(rms.mean, every.mean(0), atol=1e-12)
    np.testing.assert_allclose(rms.var, every.var(0), atol=1e-12)
    assert rms.count == 58
    x = rng.normal(size=(4, 2, 3)) * 100.0
    np.testing.assert_allclose(
        rms.normalize(x), (x - every.mean(0)) / (every.std(0) + 1e-8), rtol=1e-5
    )
    assert np.abs(rms.normalize(x)).max() > 10.0  # no clipping
    state = rms.state_dict()
    rms.frozen = True
    rms.update(rng.normal(size=(10, 2, 3)))
    np.testing.assert_array_equal(rms.mean, state["mean"])
    assert rms.count == 58
    other = GroupedRunningMeanStd(2, 3)
    other.load_state_dict(state)
    np.testing.assert_array_equal(other.var, rms.var)


def test_initialisation() -> None:
    policy = _learner(2, PPOSettings()).policy
    sd = policy.state_dict()
    for net in ("actor", "critic"):
        for key in (f"{net}.body.0.weight", f"{net}.body.1.weight", f"{net}.head.weight"):
            w = sd[key]
            fan_in, fan_out = w.shape[1:]
            limit = np.sqrt(6.0 / (fan_in + fan_out)) * (0.1 if "head" in key else 1.0)
            assert w.abs().max() <= limit
            assert w.abs().max() > 0.8 * limit  # uniform on the full range, per group
            assert not th.equal(w[0], w[1])  # groups initialised independently
        for key in (f"{net}.body.0.bias", f"{net}.body.1.bias", f"{net}.head.bias"):
            assert th.count_nonzero(sd[key]) == 0
    assert sd["actor.head.weight"].shape == (2, 64, 2 * ACT)  # state-dependent log-std
    obs = th.randn(256, 2, OBS)
    mean, log_std = policy.distribution_params(obs)
    assert log_std.abs().max() < 0.5 and mean.abs().max() < 0.5
    assert log_std.abs().mean() < 0.1

    ortho = _learner(1, PPOSettings(glorot_init=False, state_dependent_std=False)).policy
    head = ortho.state_dict()["actor.head.weight"][0]  # (64, A), orthonormal columns * 0.01
    np.testing.assert_allclose((head.T @ head).numpy(), 1e-4 * np.eye(ACT), atol=1e-9)
    assert th.count_nonzero(ortho.state_dict()["log_std"]) == 0


def test_value_clipping_max_form() -> None:
    old = th.zeros(4)
    values = th.tensor([15.0, 15.0, -3.0, 0.5])
    returns = th.tensor([20.0, 12.0, -30.0, 1.0])
    # V_clip = [10, 10, -3, 0.5]; max((V - R)^2, (V_clip - R)^2):
    #   [max(25, 100), max(9, 4), max(729, 729), max(.25, .25)]
    expected = th.tensor([100.0, 9.0, 729.0, 0.25])
    assert th.equal(clipped_value_error(values, old, returns, 10.0), expected)
    assert th.equal(
        clipped_value_error(values, old, returns, None), th.tensor([25.0, 9.0, 729.0, 0.25])
    )


def test_kl_adaptation_constructed() -> None:
    coeff = np.array([0.2, 0.2, 0.2, 0.2, 0.2])
    kl = np.array([0.03, 0.0201, 0.02, 0.005, 0.0049])
    np.testing.assert_allclose(adapt_kl_coeff(coeff, kl, 0.01), [0.3, 0.3, 0.2, 0.2, 0.1])


@pytest.mark.parametrize(("lr", "factor"), [(3e-2, 1.5), (1e-7, 0.5)])
def test_kl_adaptation_in_train(lr: float, factor: float) -> None:
    learner = _learner(2, dataclasses.replace(SMALL, lr=lr))
    data = _rollout(learner, steps=20)
    learner.rollout_buffer.compute_returns_and_advantage(data["last_val"], np.zeros(2, bool))
    stats = learner.train()
    assert (stats["kl"] > 0.02).all() if factor > 1 else (stats["kl"] < 0.005).all()
    np.testing.assert_allclose(learner.kl_coeff, 0.2 * factor)
    np.testing.assert_allclose(stats["kl_coeff"], 0.2)


def test_gaussian_math_and_fused_terms_match_references() -> None:
    gen = th.Generator().manual_seed(0)
    shape = (3, 7, ACT)
    mean, log_std, old_mean, old_log_std, act = (
        th.randn(shape, generator=gen) * 0.5 for _ in range(5)
    )
    new, old = Normal(mean, log_std.exp()), Normal(old_mean, old_log_std.exp())
    th.testing.assert_close(gaussian_log_prob(act, mean, log_std), new.log_prob(act).sum(-1))
    th.testing.assert_close(gaussian_entropy(log_std), new.entropy().sum(-1))
    th.testing.assert_close(
        gaussian_kl(old_mean, old_log_std, mean, log_std), kl_divergence(old, new).sum(-1)
    )

    old_logp = old.log_prob(act).sum(-1)
    old_v, ret, adv, values = (th.randn(3, 7, generator=gen) * 5 for _ in range(4))
    x = loss_inputs(
        th.zeros(3, 7, OBS), act, old_mean, old_log_std, old_logp, old_v, ret, adv, vf_clip=2.0
    )
    terms, clip_fraction = ppo_terms(x, mean, log_std, values, clip_range=0.2)
    ratio = th.exp(gaussian_log_prob(act, mean, log_std) - old_logp)
    expected = th.stack(
        [
            -th.minimum(ratio * adv, ratio.clamp(0.8, 1.2) * adv).mean(-1),
            gaussian_kl(old_mean, old_log_std, mean, log_std).mean(-1),
            clipped_value_error(values, old_v, ret, 2.0).mean(-1),
            log_std.sum(-1).mean(-1),
        ]
    )
    th.testing.assert_close(terms, expected)
    th.testing.assert_close(clip_fraction, ((ratio - 1).abs() > 0.2).float().mean(-1))
    # A mask weights transitions: masking the last two equals dropping them.
    mask = (th.arange(7) < 5).float()
    masked, _ = ppo_terms(x, mean, log_std, values, clip_range=0.2, mask=mask)
    first5 = type(x)(*(t[:, :5] for t in x))
    expected5, _ = ppo_terms(first5, mean[:, :5], log_std[:, :5], values[:, :5], clip_range=0.2)
    th.testing.assert_close(masked, expected5)


def test_policy_api_shapes_and_predict_clips() -> None:
    learner = _learner(4)
    policy = learner.policy
    obs = th.randn(6, 4, OBS)
    actions, values, log_prob = policy(obs)
    assert actions.shape == (6, 4, ACT) and values.shape == (6, 4) and log_prob.shape == (6, 4)
    v2, lp2, ent = policy.evaluate_actions(obs, actions)
    th.testing.assert_close(v2, values)
    th.testing.assert_close(lp2, log_prob)
    assert ent.shape == (6, 4)
    th.testing.assert_close(policy.predict_values(obs), values)
    det, _, _ = policy(obs, deterministic=True)
    th.testing.assert_close(det, policy.distribution_params(obs)[0])
    big = np.full((3, 4, OBS), 1e3, dtype=np.float32)
    with th.no_grad():
        policy.actor.head.bias.fill_(5.0)  # mean 5, far outside [-1, 1]
    clipped, _ = policy.predict(big, deterministic=True)
    assert clipped.shape == (3, 4, ACT) and np.abs(clipped).max() <= 1.0


def test_state_dict_round_trip() -> None:
    a = _learner(2)
    data = _rollout(a, steps=10)
    a.rollout_buffer.compute_returns_and_advantage(data["last_val"], np.zeros(2, bool))
    a.obs_rms.update(data["obs"].reshape(-1, 2, OBS))
    a.train()
    b = _learner(2)
    b.load_state_dict(a.state_dict())
    for key, value in a.policy.state_dict().items():
        assert th.equal(b.policy.state_dict()[key], value)
    np.testing.assert_array_equal(b.kl_coeff, a.kl_coeff)
    np.testing.assert_array_equal(b.obs_rms.mean, a.obs_rms.mean)
    assert b.minibatch_rng.integers(1 << 30) == a.minibatch_rng.integers(1 << 30)
