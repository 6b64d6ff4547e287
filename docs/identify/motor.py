# A DC motor with its winding, integrated by RK4 in plain Python (not fuzzysmc's code):
#   L di/dt = u - R i - Ke w,   J dw/dt = Kt i - b w,   dtheta/dt = w
import math, sys
R, L, Kt, Ke, J, b = 2.0, 2e-3, 0.05, 0.05, 2e-5, 1e-5
def f(x, u):
    i, w, th = x
    return ((u - R * i - Ke * w) / L, (Kt * i - b * w) / J, w)
def rk4(x, u, h):
    k1 = f(x, u); k2 = f([a + h / 2 * d for a, d in zip(x, k1)], u)
    k3 = f([a + h / 2 * d for a, d in zip(x, k2)], u); k4 = f([a + h * d for a, d in zip(x, k3)], u)
    return [a + h / 6 * (p + 2 * q + 2 * r + s) for a, p, q, r, s in zip(x, k1, k2, k3, k4)]
count = 2 * math.pi / 100  # 100 counts per revolution: 3.6 degrees
dt = 1e-6
with open("step.csv", "w") as out:  # 12 V from the first sample; a row each time the count changes
    out.write("% hobby motor, 12 V step, encoder logged on every count\ntime_us;voltage;position\n0;12;0\n")
    x, c, t = [0.0, 0.0, 0.0], 0, 0.0
    while t < 0.4:
        x = rk4(x, 12.0, dt); t += dt
        if math.floor(x[2] / count) > c:
            c = math.floor(x[2] / count); out.write(f"{round(t * 1e6)};12;{c}\n")
with open("check.csv", "w") as out:  # another day: steps of several levels, logged at 1 kHz
    out.write("time_us;voltage;position\n")
    x, levels = [0.0, 0.0, 0.0], [6, -3, 9, -6, 3, 12, -9, 0]
    for k in range(800):
        u = levels[(k // 100) % len(levels)]
        out.write(f"{k * 1000};{u};{math.floor(x[2] / count)}\n")
        for _ in range(1000): x = rk4(x, u, dt)
