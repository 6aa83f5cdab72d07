"""Grouped PPO learner: equivalence to separate learners, GAE, buffer, init, losses."""

from __future__ import annotations

import dataclasses

import gymnasium
import numpy as np
import pytest
import torch as th
from torch.distributions import Normal, kl_divergence

from worker.agents.ppo.buffers import GroupedRolloutBuffer
from worker.agents.ppo.core import (
    GroupedRunningMeanStd,
    adam_step,
    adapt_kl_coeff,
    clip_grad_per_group,
    gaussian_entropy,
    gaussian_log_prob,
)
from worker.agents.ppo.learner import GroupedPPO
from worker.agents.ppo.loss import loss_inputs, ppo_terms
from worker.agents.ppo.packed import StackedTrainer, can_stack
from worker.agents.ppo.policies import GroupedActorCriticPolicy
from worker.agents.ppo.recurrent import (
    GroupedLSTM,
    GroupedLSTMStates,
    GroupedRecurrentActorCriticPolicy,
    GroupedRecurrentRolloutBuffer,
)
from worker.agents.ppo.settings import PPOSettings

OBS, ACT = 5, 2


def gaussian_kl(
    mean0: th.Tensor, log_std0: th.Tensor, mean1: th.Tensor, log_std1: th.Tensor
) -> th.Tensor:
    """Reference: KL(p0 || p1) of diagonal Gaussians in closed form, summed over the last axis
    (RLlib's PPO penalty is ``prev_dist.kl(curr_dist)``: p0 = old, p1 = new)."""
    var_ratio = th.exp(2.0 * (log_std0 - log_std1))
    mahalanobis = (mean0 - mean1).square() * th.exp(-2.0 * log_std1)
    return (log_std1 - log_std0 + 0.5 * (var_ratio + mahalanobis) - 0.5).sum(-1)


def clipped_value_error(
    values: th.Tensor, old_values: th.Tensor, returns: th.Tensor, clip: float | None
) -> th.Tensor:
    """Reference: RLlib's elementwise value error max((V - R)^2, (V_clipped - R)^2), with
    V_clipped = V_old + clip(V - V_old, -clip, clip) (absolute), no 1/2 factor."""
    error = (values - returns).square()
    if clip is None:
        return error
    clipped = old_values + (values - old_values).clamp(-clip, clip)
    return th.maximum(error, (clipped - returns).square())

SMALL = PPOSettings(lr=1e-2, n_epochs=3, minibatch_size=16, hidden=(16, 16))


def _learner(g: int, settings: PPOSettings = SMALL, n_envs: int = 2, cap: int = 40) -> GroupedPPO:
    return GroupedPPO(g, OBS, ACT, n_envs, cap, settings, seed=0)


def _ff(learner: GroupedPPO) -> GroupedActorCriticPolicy:
    assert isinstance(learner.policy, GroupedActorCriticPolicy)
    return learner.policy


def _rec(learner: GroupedPPO) -> GroupedRecurrentActorCriticPolicy:
    assert isinstance(learner.policy, GroupedRecurrentActorCriticPolicy)
    return learner.policy


def _add(buf: GroupedRolloutBuffer, states: GroupedLSTMStates | None, *args: np.ndarray) -> None:
    """Add to either buffer kind (the recurrent one also takes the input LSTM states)."""
    env_ids, obs, act, val, logp, start = args
    if states is None:
        buf.add(env_ids, obs, act, val, logp, start)
    else:
        assert isinstance(buf, GroupedRecurrentRolloutBuffer)
        buf.add(env_ids, obs, act, val, logp, start, lstm_states=states)


def _act(
    learner: GroupedPPO, obs: np.ndarray, states: GroupedLSTMStates | None, start: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, GroupedLSTMStates | None]:
    policy = learner.policy
    with th.no_grad():
        if states is None:
            act, val, logp = policy(th.as_tensor(obs))
            return act.numpy(), val.numpy(), logp.numpy(), None
        act, val, logp, states = policy(th.as_tensor(obs), states, th.as_tensor(start))
    return act.numpy(), val.numpy(), logp.numpy(), states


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
    keys = ("obs", "act", "val", "logp", "rew", "done", "start", "states")
    rec: dict[str, list[np.ndarray]] = {k: [] for k in keys}
    recurrent = learner.settings.recurrent
    states = _rec(learner).initial_state(e) if recurrent else None
    start = np.ones(e, dtype=bool)
    for _ in range(steps):
        obs = (rng.normal(size=(e, g, OBS)) * (1 + np.arange(g))[:, None]).astype(np.float32)
        act, val, logp, next_states = _act(learner, obs, states, start)
        rew = rng.normal(size=(e, g)) * scale
        done = rng.random(e) < 0.15
        _add(buf, states, envs, obs, act, val, logp, start)
        if states is not None:
            rec["states"].append(th.stack(states).numpy())  # (4, G, E, H)
        buf.set_outcome(envs, rew, done)
        for k, v in (("obs", obs), ("act", act), ("val", val), ("logp", logp), ("rew", rew)):
            rec[k].append(v)
        rec["done"].append(done)
        rec["start"].append(start)
        states, start = next_states, done
    # A pending transition at the end: discarded by GAE, its value is the bootstrap.
    last_obs = rng.normal(size=(e, g, OBS)).astype(np.float32)
    act, val, logp, _ = _act(learner, last_obs, states, start)
    _add(buf, states, envs, last_obs, act, val, logp, start)
    out = {k: np.stack(v) for k, v in rec.items() if v}
    out["last_val"] = val
    return out


def _feed(learner: GroupedPPO, data: dict[str, np.ndarray], group: int) -> None:
    """Give a G = 1 learner group ``group``'s slice of recorded data."""
    buf = learner.rollout_buffer
    envs = np.arange(buf.n_envs)
    sl = slice(group, group + 1)
    for t in range(data["obs"].shape[0]):
        args = (
            envs,
            data["obs"][t][:, sl],
            data["act"][t][:, sl],
            data["val"][t][:, sl],
            data["logp"][t][:, sl],
            data["start"][t],
        )
        states = None
        if "states" in data:
            states = GroupedLSTMStates(*th.as_tensor(data["states"][t][:, sl]))
        _add(buf, states, *args)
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
    "recurrent": dataclasses.replace(SMALL, recurrent=True, lstm_size=8, seq_len=4),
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
    if name == "free_std_no_vf_clip_raw_adv":  # reward scales differ: so does the KL adaptation
        assert len(set(grouped.kl_coeff.tolist())) > 1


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
            high.add(env, obs, act, np.array([[hl_values[t // 5]]]), one, np.array([t == 0]))
        low.add(env, obs, act, one, one, np.array([t == 0]))  # V = 1, reward 1
        low.set_outcome(env, one, np.array([t == 11]))
        if t in (4, 9, 11):  # window end, or episode end after step 11
            high.set_outcome(env, np.array([[hl_rewards[t // 5]]]), np.array([t == 11]))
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

    every = buf.training_batch().observations
    plan = buf.minibatch_plan(3, np.random.default_rng(0))
    marks = np.concatenate([every[mb.indices, 0, 0].numpy() for mb in plan])
    assert sorted(marks.tolist()) == [0.0, 1.0, 2.0, 3.0, 10.0, 11.0, 12.0]
    batch = buf.training_batch()
    assert batch.observations.shape == (7, 2, OBS)
    np.testing.assert_allclose(batch.returns.numpy(), batch.advantages.numpy())

    # Next rollout: env 0's pending decision is carried over and closes there.
    buf.reset()
    assert buf.size() == 0
    np.testing.assert_array_equal(buf.opened, [1, 0])
    assert buf.observations[0, 0, 0, 0] == 99.0
    close(0, 5.0, False)
    add(1, 20.0, False)
    assert buf.size() == 1 and buf.rewards[0, 0, 1] == 10.0
    buf.reset(carry_pending=False)
    assert buf.size() == 0 and not buf.pending.any()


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
    policy = _ff(_learner(2, PPOSettings()))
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
    new_log_prob = new.log_prob(act)  # type: ignore[no-untyped-call]
    new_entropy = new.entropy()  # type: ignore[no-untyped-call]
    th.testing.assert_close(gaussian_log_prob(act, mean, log_std), new_log_prob.sum(-1))
    th.testing.assert_close(gaussian_entropy(log_std), new_entropy.sum(-1))
    th.testing.assert_close(
        gaussian_kl(old_mean, old_log_std, mean, log_std), kl_divergence(old, new).sum(-1)
    )

    old_logp = old.log_prob(act).sum(-1)  # type: ignore[no-untyped-call]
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
    policy = _ff(_learner(4))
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


# --------------------------------------------------------------------------- recurrent

RECURRENT = VARIANTS["recurrent"]


def test_grouped_lstm_matches_torch_lstm() -> None:
    lstm = GroupedLSTM(2, 3, 4)
    lstm.reset_parameters()
    with th.no_grad():
        lstm.bias.normal_()
    x = th.randn(2, 6, 5, 3)  # (G, L, S, in)
    h0, c0 = th.randn(2, 5, 4), th.randn(2, 5, 4)
    out, (h, c) = lstm(x, (h0, c0), th.zeros(6, 5))
    for g in range(2):
        ref = th.nn.LSTM(3, 4)
        weights = {
            "weight_ih_l0": lstm.weight_ih[g].T,
            "weight_hh_l0": lstm.weight_hh[g].T,
            "bias_ih_l0": lstm.bias[g, 0],
            "bias_hh_l0": th.zeros(16),
        }
        ref.load_state_dict({k: v.detach() for k, v in weights.items()})
        with th.no_grad():
            expected, (he, ce) = ref(x[g], (h0[g : g + 1], c0[g : g + 1]))
        th.testing.assert_close(out[g], expected)
        th.testing.assert_close(h[g], he[0])
        th.testing.assert_close(c[g], ce[0])
    # Keras init: forget-gate bias 1, orthogonal recurrent kernel.
    lstm.reset_parameters()
    assert th.equal(lstm.bias[0, 0, 4:8], th.ones(4)) and th.count_nonzero(lstm.bias) == 2 * 4
    w = lstm.weight_hh[0]  # (H, 4H), orthonormal rows
    th.testing.assert_close(w @ w.T, th.eye(4))


def test_recurrent_reset_at_episode_start() -> None:
    policy = _rec(_learner(2, RECURRENT))
    obs = th.randn(3, 2, OBS)
    random_states = GroupedLSTMStates(*(th.randn(2, 3, 8) for _ in range(4)))
    zero = policy.initial_state(3)
    starts = th.tensor([1.0, 0.0, 1.0])
    a, v, lp, _ = policy(obs, random_states, starts, deterministic=True)
    a0, v0, lp0, _ = policy(obs, zero, starts, deterministic=True)
    th.testing.assert_close(a[[0, 2]], a0[[0, 2]])
    th.testing.assert_close(v[[0, 2]], v0[[0, 2]])
    assert not th.allclose(a[1], a0[1])  # env 1 kept its (random) state
    actions, state = policy.predict(obs.numpy() * 100.0, None, np.ones(3))
    assert actions.shape == (3, 2, ACT) and np.abs(actions).max() <= 1.0
    assert len(state) == 4 and state[0].shape == (2, 3, 8)


def test_sequence_table_cuts_at_length_and_episode_starts() -> None:
    learner = GroupedPPO(1, OBS, ACT, 2, 20, dataclasses.replace(RECURRENT, seq_len=3), seed=0)
    buf = learner.rollout_buffer
    assert isinstance(buf, GroupedRecurrentRolloutBuffer)
    states = _rec(learner).initial_state(1)
    zero = np.zeros((1, 1))
    # env 0: 8 transitions, episode starts at 0 and 5; env 1: 4 transitions, no start.
    for env, n, starts in ((0, 8, {0, 5}), (1, 4, set())):
        for t in range(n):
            marker = np.full((1, 1, OBS), 10.0 * env + t)
            e = np.array([env])
            buf.add(e, marker, np.zeros((1, 1, ACT)), zero, zero, np.array([t in starts]), states)
            buf.set_outcome(e, zero, np.array([t + 1 in starts]))
    table = buf.sequence_table()
    # flat (env-major) index: env 0 -> 0..7, env 1 -> 8..11
    np.testing.assert_array_equal(table.first, [0, 3, 5, 8, 11])
    np.testing.assert_array_equal(table.lengths, [3, 2, 3, 3, 1])
    mb = buf.full_plan()
    assert mb.sequences is not None
    steps, n_seq = mb.sequences.episode_starts.shape
    assert (steps, n_seq) == (3, 5)
    mask = mb.sequences.mask.view(steps, n_seq)
    np.testing.assert_array_equal(mask.sum(0).numpy(), [3, 2, 3, 3, 1])
    obs = buf.training_batch().observations[:, 0, 0]
    marks = obs[mb.indices].view(steps, n_seq)
    np.testing.assert_array_equal(marks[:, 0].numpy(), [0, 1, 2])
    np.testing.assert_array_equal(marks[:, 2].numpy(), [5, 6, 7])
    np.testing.assert_array_equal(mb.sequences.episode_starts[0].numpy(), [1, 0, 1, 0, 0])

    generator = np.random.default_rng(0)
    seen: list[float] = []
    sizes = []
    for batch in buf.minibatch_plan(4, generator):
        assert batch.sequences is not None
        real = batch.sequences.mask.bool()
        sizes.append(int(real.sum()))
        seen.extend(obs[batch.indices[real]].tolist())
    assert min(sizes[:-1]) >= 4  # a minibatch closes once it has >= 4 steps (the last may not)
    assert sorted(seen) == sorted(obs.tolist())  # every transition exactly once


def test_recurrent_training_replays_rollout_distribution() -> None:
    """Stored states at sequence starts + recomputation inside sequences = rollout outputs."""
    learner = _learner(2, RECURRENT)
    _rollout(learner, steps=25)
    buf = learner.rollout_buffer
    batch = buf.training_batch()
    plan = buf.full_plan()
    assert plan.sequences is not None
    obs = batch.observations.transpose(0, 1).index_select(1, plan.indices)
    with th.no_grad():
        mean, log_std, values = learner.policy.evaluate_group_major(obs, plan.sequences)
    real = plan.sequences.mask.bool()
    rows = plan.indices[real]
    actions = batch.actions.transpose(0, 1)[:, rows]
    log_prob = gaussian_log_prob(actions, mean[:, real], log_std[:, real])
    th.testing.assert_close(log_prob, batch.old_log_prob.T[:, rows], atol=1e-5, rtol=0)
    th.testing.assert_close(values[:, real], batch.old_values.T[:, rows], atol=1e-5, rtol=0)


def _feed_all(learner: GroupedPPO, data: dict[str, np.ndarray]) -> None:
    """Give a learner every group of recorded feed-forward data."""
    buf = learner.rollout_buffer
    envs = np.arange(buf.n_envs)
    for t in range(data["obs"].shape[0]):
        buf.add(envs, data["obs"][t], data["act"][t], data["val"][t], data["logp"][t],
                data["start"][t])
        buf.set_outcome(envs, data["rew"][t], data["done"][t])
    buf.compute_returns_and_advantage(data["last_val"], np.zeros(buf.n_envs, dtype=bool))


@pytest.mark.parametrize("groups", [1, 3])
@pytest.mark.parametrize("name", ["rllib_defaults", "free_std_no_vf_clip_raw_adv"])
def test_pack_update_equals_separate_updates(name: str, groups: int) -> None:
    """The run dimension: R runs' learners updated as one stacked learner == R separate
    updates (own parameters, Adam, clipping, KL coefficient, advantage standardisation and
    minibatch permutation), over two updates (Adam moments carried between them)."""
    settings = VARIANTS[name]
    runs, twins = [], []
    for r in range(3):
        run = GroupedPPO(groups, OBS, ACT, 2, 40, settings, seed=10 + r)
        data = _rollout(run, steps=30, seed=r + 1, reward_scale=np.full(groups, 3.0 ** r))
        run.rollout_buffer.compute_returns_and_advantage(data["last_val"],
                                                         np.zeros(2, dtype=bool))
        twin = GroupedPPO(groups, OBS, ACT, 2, 40, settings, seed=99)
        twin.load_state_dict(run.state_dict())
        _feed_all(twin, data)
        runs.append(run)
        twins.append(twin)
    assert can_stack(runs)
    stacked = StackedTrainer(runs)
    for _ in range(2):
        pack_stats = stacked.train()
        for run, twin, stats in zip(runs, twins, pack_stats, strict=True):
            alone = twin.train()
            for key, value in alone.items():
                np.testing.assert_allclose(stats[key], value, atol=1e-6, err_msg=key)
            np.testing.assert_allclose(run.kl_coeff, twin.kl_coeff, atol=1e-12)
            own = dict(run.policy.named_parameters())
            for key, p in twin.policy.named_parameters():
                np.testing.assert_allclose(own[key].detach(), p.detach(), atol=1e-6, err_msg=key)
                a, b = run.policy.optimizer.state[own[key]], twin.policy.optimizer.state[p]
                assert float(a["step"]) == float(b["step"])
                np.testing.assert_allclose(a["exp_avg_sq"], b["exp_avg_sq"], atol=1e-9)
            assert run.minibatch_rng.bit_generator.state == twin.minibatch_rng.bit_generator.state
    assert not np.allclose(dict(runs[0].policy.named_parameters())["actor.head.weight"].detach(),
                           dict(runs[1].policy.named_parameters())["actor.head.weight"].detach())


def test_adam_step_and_clip_are_bit_identical_to_torch() -> None:
    """The fast update step (fused Adam kernels called directly, clipping by foreach) gives
    the very bits of ``optimizer.step()`` and a per-tensor clipping loop."""
    settings = PPOSettings()
    pols = []
    for _ in range(2):
        th.manual_seed(0)
        pols.append(GroupedActorCriticPolicy(
            gymnasium.spaces.Box(-np.inf, np.inf, (3, 5), np.float32),
            gymnasium.spaces.Box(-1.0, 1.0, (3, 2), np.float32), lambda _: 3e-4, settings))
    obs = th.randn(3, 64, 5)
    for _ in range(4):
        for k, pol in enumerate(pols):
            mean, log_std, values = pol.evaluate_group_major(obs)
            pol.optimizer.zero_grad(set_to_none=True)
            (mean.square().sum() + values.sum() + log_std.sum()).backward()
            params = list(pol.parameters())
            if k == 0:
                grads = [p.grad for p in params if p.grad is not None]
                norms = th.linalg.vector_norm(th.cat([x.reshape(3, -1) for x in grads], 1), dim=1)
                coef = (0.5 / (norms + 1e-6)).clamp(max=1.0)
                for x in grads:
                    x.mul_(coef.view(3, *([1] * (x.dim() - 1))))
                pol.optimizer.step()
            else:
                clip_grad_per_group(params, 3, 0.5)
                adam_step(pol.optimizer)
    for a, b in zip(pols[0].parameters(), pols[1].parameters(), strict=True):
        assert th.equal(a, b)
    for a, b in zip(pols[0].optimizer.state.values(), pols[1].optimizer.state.values(),
                    strict=True):
        assert all(th.equal(a[k], b[k]) for k in ("step", "exp_avg", "exp_avg_sq"))
