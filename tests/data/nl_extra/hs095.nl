g3 1 1 0	# problem unknown
 6 4 1 0 0 	# vars, constraints, objectives, ranges, eqns
 4 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 5 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 20 6 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o54
5
o16
o2
o2
n169
v0
v1
o16
o2
o2
n3580
v1
v3
o16
o2
o2
n3810
v2
v3
o16
o2
o2
n18500
v2
v4
o16
o2
o2
n24300
v3
v4
C1
o54
4
o16
o2
o2
n139
v0
v1
o16
o2
o2
n2450
v2
v3
o16
o2
o2
n16600
v2
v4
o16
o2
o2
n17200
v3
v4
C2
o2
o2
n26000
v2
v3
C3
o16
o2
o2
n14000
v0
v4
O0 0
n0
x6
0 0
1 0
2 0
3 0
4 0
5 0
r
2 4.97
2 -1.88
2 -29.08
2 -78.02
b
0 0 0.31
0 0 0.068
0 0 0.042
0 0 0.028
0 0 0.0134
0 0 0.046
k5
3
5
9
13
16
J0 6
0 17.1
1 204.2
2 212.3
3 623.4
4 1495.5
5 38.2
J1 6
0 17.9
1 113.9
2 169.7
3 337.8
4 1385.2
5 36.8
J2 3
2 -70
3 -819
5 -273
J3 5
0 159.9
2 587
3 391
4 2198
5 -311
G0 6
0 4.3
1 63.3
2 15.8
3 68.5
4 4.7
5 31.8
