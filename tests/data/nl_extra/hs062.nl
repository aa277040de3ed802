g3 1 1 0	# problem unknown
 3 1 1 0 1 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 3 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 3 3 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
n0
O0 0
o2
n-32.174
o54
3
o2
n255
o43
o3
o54
4
v0
v1
v2
n0.03
o54
4
o2
n0.09
v0
v1
v2
n0.03
o2
n280
o43
o3
o54
3
v1
v2
n0.03
o54
3
o2
n0.07
v1
v2
n0.03
o2
n290
o43
o3
o0
v2
n0.03
o0
o2
n0.13
v2
n0.03
x3
0 0.7
1 0.2
2 0.1
r
4 1
b
0 0 1
0 0 1
0 0 1
k2
1
2
J0 3
0 1
1 1
2 1
G0 3
0 0
1 0
2 0
