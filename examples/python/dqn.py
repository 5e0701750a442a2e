#!/usr/bin/python3
"""A short DQN on guidescout.vector_env, in PyTorch: one Q-network per scout, trained
noise-free (mode norm, as the report trains) on gs-train's worlds, then saved as a
model folder and evaluated on gs-eval's worlds with load_policy (the Eigen networks,
exactly as gs-eval would act). On FindingTreat it reaches Norm <= 4.0 (the floor is
3.363) in about two minutes of training on a 2-core machine; docs/PYTHON.md shows a run.

usage: examples/python/dqn.py [--config finding_treat] [--steps 1500000] [--out DIR]
       (with PYTHONPATH=build/python from the repository's root)
"""
import argparse
import os
import time

import numpy as np
import torch
from torch import nn

import guidescout


def q_network(inputs, hidden):
    layers, width = [], inputs
    for h in hidden:
        layers += [nn.Linear(width, h), nn.ReLU()]
        width = h
    return nn.Sequential(*layers, nn.Linear(width, 5))


class Replay:
    """Transitions of the whole team: (obs, actions, team reward, next obs, terminal)."""

    def __init__(self, capacity, scouts, fields):
        self.obs = np.zeros((capacity, scouts, fields), np.uint8)
        self.next_obs = np.zeros_like(self.obs)
        self.actions = np.zeros((capacity, scouts), np.int64)
        self.rewards = np.zeros(capacity, np.float32)
        self.terminal = np.zeros(capacity, np.float32)
        self.capacity, self.size, self.at = capacity, 0, 0

    def add(self, obs, actions, rewards, next_obs, terminal):
        n = len(obs)
        rows = (self.at + np.arange(n)) % self.capacity
        self.obs[rows], self.actions[rows], self.rewards[rows] = obs, actions, rewards
        self.next_obs[rows], self.terminal[rows] = next_obs, terminal
        self.at = (self.at + n) % self.capacity
        self.size = min(self.size + n, self.capacity)

    def sample(self, rng, batch):
        rows = rng.integers(0, self.size, size=batch)
        return (torch.from_numpy(self.obs[rows]), torch.from_numpy(self.actions[rows]),
                torch.from_numpy(self.rewards[rows]), torch.from_numpy(self.next_obs[rows]),
                torch.from_numpy(self.terminal[rows]))


def train(args):
    env = guidescout.vector_env(args.envs, config=args.config, mode="norm", seed=args.seed, seed_stream="train",
                                max_steps=args.max_steps, model=None)
    scouts, fields = len(env.possible_agents), env.single_observation_space.shape[0]
    scale = 1.0 / (env.config.grid - 1)  # coordinates to [0, 1]; folded into the saved first layer
    torch.manual_seed(args.seed)
    online = [q_network(fields, args.hidden) for _ in range(scouts)]
    target = [q_network(fields, args.hidden) for _ in range(scouts)]
    for t, o in zip(target, online):
        t.load_state_dict(o.state_dict())
    optimiser = torch.optim.Adam([p for net in online for p in net.parameters()], lr=args.lr)
    replay = Replay(args.replay, scouts, fields)
    rng = np.random.default_rng(args.seed)
    obs, _ = env.reset(seed=args.seed)
    start, last_report, recent = time.time(), 0.0, []
    iterations = args.steps // args.envs
    for it in range(iterations):
        epsilon = max(args.epsilon_end, 1.0 - (1.0 - args.epsilon_end) * it / (args.explore * iterations))
        with torch.no_grad():
            x = torch.from_numpy(obs).float() * scale
            greedy = torch.stack([online[i](x[:, i]).argmax(1) for i in range(scouts)], 1).numpy()
        explore = rng.random((args.envs, scouts)) < epsilon
        actions = np.where(explore, rng.integers(0, 5, size=(args.envs, scouts)), greedy)
        next_obs, rewards, terminated, truncated, info = env.step(actions)
        keep = ~truncated  # a truncated step's next observation is the next episode's: not a transition
        replay.add(obs[keep], actions[keep], rewards[keep, 0] * args.reward_scale, next_obs[keep],
                   terminated[keep].astype(np.float32))
        recent += list(info["final_steps"][terminated | truncated])
        obs = next_obs
        if replay.size >= args.warmup:
            for _ in range(args.updates):
                learn(online, target, optimiser, replay.sample(rng, args.batch), scale, args)
        now = time.time() - start
        if now - last_report >= 5 or it == iterations - 1:
            last_report = now
            done = (it + 1) * args.envs
            rate = done / max(now, 1e-9)
            print(f"dqn: {done:,}/{args.steps:,} env steps, {rate:,.0f} steps/s, ETA {(args.steps - done) / rate:.0f}s, "
                  f"epsilon {epsilon:.2f}, recent episode length {np.mean(recent[-500:]) if recent else float('nan'):.2f}",
                  flush=True)
    layers = [[(m.weight.detach().numpy(), m.bias.detach().numpy()) for m in net if isinstance(m, nn.Linear)]
              for net in online]
    guidescout.save_model(args.out, layers, env.config, input_scale=scale)
    return time.time() - start


def learn(online, target, optimiser, batch, scale, args):
    obs, actions, rewards, next_obs, terminal = batch
    x, x_next = obs.float() * scale, next_obs.float() * scale
    loss = 0.0
    for i, (net, slow) in enumerate(zip(online, target)):
        q = net(x[:, i]).gather(1, actions[:, i:i + 1]).squeeze(1)
        with torch.no_grad():  # double DQN: the online network picks, the target network values
            pick = net(x_next[:, i]).argmax(1, keepdim=True)
            value = slow(x_next[:, i]).gather(1, pick).squeeze(1)
            goal = rewards + args.gamma * (1.0 - terminal) * value
        loss = loss + nn.functional.smooth_l1_loss(q, goal)
    optimiser.zero_grad()
    loss.backward()
    optimiser.step()
    with torch.no_grad():
        for net, slow in zip(online, target):
            for p, p_slow in zip(net.parameters(), slow.parameters()):
                p_slow.mul_(1 - args.tau).add_(p, alpha=args.tau)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", default="finding_treat")
    parser.add_argument("--out", default=os.path.join("runs", "python_dqn"))
    parser.add_argument("--steps", type=int, default=1_500_000, help="environment steps (all worlds)")
    parser.add_argument("--envs", type=int, default=64)
    parser.add_argument("--max-steps", type=int, default=100, help="a training episode is truncated here")
    parser.add_argument("--hidden", type=int, nargs="+", default=[128, 128])
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--batch", type=int, default=256)
    parser.add_argument("--updates", type=int, default=1, help="gradient steps per vector step")
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--tau", type=float, default=0.01)
    parser.add_argument("--replay", type=int, default=200_000)
    parser.add_argument("--warmup", type=int, default=5_000)
    parser.add_argument("--explore", type=float, default=0.5, help="share of the run over which epsilon falls")
    parser.add_argument("--epsilon-end", type=float, default=0.05)
    parser.add_argument("--reward-scale", type=float, default=0.1)
    parser.add_argument("--eval-episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(1)  # small networks: one thread is fastest, and leaves the other core to the env
    seconds = train(args)
    mean, ci = guidescout.evaluate(args.out, mode="norm", episodes=args.eval_episodes)
    print(f"dqn: trained {args.steps:,} env steps in {seconds:.0f}s; model in {args.out}")
    print(f"dqn: Norm {mean:.2f} ± {ci:.2f} over {args.eval_episodes} evaluation episodes "
          f"(gs-eval --config {os.path.join(args.out, 'config.yaml')} --mode norm gives the same)")


if __name__ == "__main__":
    main()
