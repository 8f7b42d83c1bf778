# The plant set of the reality benchmark (docs/bench/reality): a UR5e that carries an undeclared payload of up
# to 5 kg whose centre of mass lies within 0.1 m of the TCP on each axis, whose links' masses and inertias are
# off by up to 10 %, with viscous joint friction and a 2 ms control delay. The friction value is an estimate
# (Universal Robots publishes none): 0.5 N m s/rad costs the wrist joints 1.6 N m at their 3.14 rad/s, the
# order of a harmonic drive's viscous loss.
payload: [0, 5]
com: 0.1
inertia: 0.1
viscous: 0.5
delay: 2
