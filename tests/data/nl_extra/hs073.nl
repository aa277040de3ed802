g3 1 1 0	# problem unknown
 4 3 1 0 1 	# vars, constraints, objectives, ranges, eqns
 1 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 4 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 12 4 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o2
n-1.645
o39
o54
4
o2
n0.28
o5
v0
n2
o2
n0.19
o5
v1
n2
o2
n20.5
o5
v2
n2
o2
n0.62
o5
v3
n2
C1
n0
C2
n0
O0 0
n0
x4
0 1
1 1
2 1
3 1
r
2 21.0
2 5
4 1
b
2 0
2 0
2 0
2 0
k3
3
6
9
J0 4
0 12
1 11.9
2 41.8
3 52.1
J1 4
0 2.3
1 5.6
2 11.1
3 1.3
J2 4
0 1
1 1
2 1
3 1
G0 4
0 24.55
1 26.75
2 39
3 40.5
