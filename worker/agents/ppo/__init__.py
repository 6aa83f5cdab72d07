"""Grouped PPO: the G identically shaped controllers of one level as one learner.

A level of an architecture (the 4 leg controllers of Dec, the central policy of
Cen, the HLCs of D_D, ...) is one :class:`GroupedPPO`. Every parameter carries a
leading group axis and forward passes are batched matmuls, but the controllers
stay independent learners (spec 6.1): own actor, critic, normaliser, advantages,
reward, KL coefficient and optimiser moments, no parameter sharing. The total
loss is the sum of the per-group losses, so each group's gradient is exactly
its own; gradient clipping is per group and Adam is elementwise, so one step
equals G separate PPO steps.

Public tensors are batch-major, ``(B, G, ...)``; the networks work group-major,
``(G, B, ...)``, internally. The module knows nothing about environments: an
external collector normalises observations with :class:`GroupedRunningMeanStd`,
fills :class:`GroupedRolloutBuffer` and calls :meth:`GroupedPPO.train`.

RLlib 1.x PPO behaviour reproduced (spec 8.1, 13.5): adaptive KL penalty,
absolute value clipping in the max form, whole-batch advantage standardisation,
state-dependent log-std head, 0.01-scaled Glorot heads, Adam epsilon 1e-8.

Modules, each importing only those before it: ``core`` (types, normaliser, math, grouped
networks), ``policies`` (feed-forward), ``buffers``, ``recurrent`` (LSTM policy and
buffer), ``loss``, ``learner`` (:class:`GroupedPPO`), ``packed`` (one update for the same
level of R runs).
"""
