"""PPO hyperparameters of one level (:class:`PPOSettings`): what a learner needs, and what
a :class:`worker.config.train.TrainConfig` nests under ``ppo``."""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Final

from worker.checks import check_bools, check_float, check_int
from worker.errors import ConfigError

MAX_BATCH: Final = 10_000_000
"""Most transitions of a train batch (and of a minibatch)."""
DEFAULT_LR: Final = 3e-4
"""Task 1's learning rate; what a learner uses when its settings leave ``lr`` unset."""


@dataclass(frozen=True)
class PPOSettings:
    """PPO hyperparameters of one level; defaults reproduce RLlib 1.x PPO (spec 8.1, 13.5)."""

    lr: float | None = None
    """Adam learning rate (constant); None: the task's (3e-4 in Task 1, 3e-5 in Tasks 2, 3)."""
    n_epochs: int = 10
    """SGD passes over the train batch per iteration (RLlib ``num_sgd_iter``; flat key
    ``epochs``)."""
    minibatch_size: int = 128
    """Transitions per minibatch, per controller (RLlib ``sgd_minibatch_size``); recurrent:
    time steps."""
    gamma: float = 0.99
    """Discount per decision of this level (a high level discounts per window)."""
    gae_lambda: float = 0.95
    """GAE lambda, per decision of this level."""
    clip_range: float = 0.2
    """PPO ratio clip (RLlib ``clip_param``)."""
    vf_coef: float = 0.5
    """Value loss weight (RLlib ``vf_loss_coeff``); the value loss has no 1/2 factor."""
    ent_coef: float = 0.0
    """Entropy bonus weight (RLlib ``entropy_coeff``; 0 as in the reference)."""
    max_grad_norm: float = 0.5
    """Per-controller global gradient norm clip (RLlib ``grad_clip``)."""
    kl_coeff: float = 0.2
    """Initial coefficient of the KL(old || new) penalty added to the loss."""
    kl_target: float = 0.01
    """KL target of the adaptive coefficient."""
    adaptive_kl: bool = True
    """After each iteration: coeff x1.5 if KL > 2 target, x0.5 if KL < target / 2."""
    vf_clip: float | None = 10.0
    """Absolute clip of the value change around the old value; the loss is
    max(unclipped, clipped) squared error. None: unclipped squared error."""
    normalize_advantage: bool = True
    """Standardise advantages per controller over the whole train batch."""
    state_dependent_std: bool = True
    """Actor head outputs 2 * act_dim (mean, log-std); False: a free log-std per controller."""
    glorot_init: bool = True
    """Hidden xavier_uniform gain 1, both heads gain 0.1 (RLlib's 0.01-scaled
    VarianceScaling), zero biases. False: SB3 orthogonal init (sqrt 2, 0.01, 1)."""
    adam_eps: float = 1e-8
    """Adam epsilon (TF1 default)."""
    hidden: tuple[int, ...] = (64, 64)
    """Hidden layer widths of actor and critic (tanh)."""
    recurrent: bool = False
    """Dense-Dense-LSTM-head actor and a separate critic of the same layout (spec 8.2). Chosen
    per level by the engine (Task 3's high and flat levels); a TrainConfig leaves it false."""
    lstm_size: int = 64
    """LSTM cell size of the recurrent variant."""
    seq_len: int = 20
    """Truncated BPTT sequence length of the recurrent variant (RLlib ``max_seq_len``)."""

    def validate(self) -> None:
        """Check every field; errors name the field by its flat key (``lr``, ``epochs``, ...)."""
        if self.lr is not None:
            check_float(self, "lr", 0.0, 1.0, open_low=True)
        check_int(self, "n_epochs", 1, 1000, name="epochs")
        check_int(self, "minibatch_size", 1, MAX_BATCH)
        check_float(self, "gamma", 0.0, 1.0)
        check_float(self, "gae_lambda", 0.0, 1.0)
        check_float(self, "clip_range", 0.0, 10.0, open_low=True)
        check_float(self, "vf_coef", 0.0, 1e6)
        check_float(self, "ent_coef", 0.0, 1e6)
        check_float(self, "max_grad_norm", 0.0, 1e9, open_low=True)
        check_float(self, "kl_coeff", 0.0, 1e6)
        check_float(self, "kl_target", 0.0, 1e6, open_low=True)
        check_float(self, "adam_eps", 0.0, 1.0, open_low=True)
        if self.vf_clip is not None:
            check_float(self, "vf_clip", 0.0, 1e9, open_low=True)
        check_bools(self, ("adaptive_kl", "normalize_advantage", "state_dependent_std",
                      "glorot_init", "recurrent"))
        if not isinstance(self.hidden, tuple) or not self.hidden or not all(
            isinstance(h, int) and not isinstance(h, bool) and 1 <= h <= 4096
            for h in self.hidden
        ):
            raise ConfigError(f"hidden must list 1 to n layer widths in [1, 4096], got "
                              f"{self.hidden!r}")
        check_int(self, "lstm_size", 1, 4096)
        check_int(self, "seq_len", 1, 100_000)


PPO_FIELDS: Final = tuple(f.name for f in fields(PPOSettings))
PPO_ALIASES: Final = {"epochs": "n_epochs"}
"""Flat keys whose PPOSettings field has another name."""
FLAT_PPO_KEYS: Final = frozenset(
    {*PPO_FIELDS, *PPO_ALIASES} - {"recurrent"}
)
"""PPO keys accepted at the top level of a config mapping (the flat form)."""
