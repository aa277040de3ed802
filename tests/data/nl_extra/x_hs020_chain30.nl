g3 1 1 0	# problem unknown
 30 45 1 0 0 	# vars, constraints, objectives, ranges, eqns
 45 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 30 30 30 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 90 30 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o5
v1
n2
C1
o5
v0
n2
C2
o0
o5
v0
n2
o5
v1
n2
C3
o5
v3
n2
C4
o5
v2
n2
C5
o0
o5
v2
n2
o5
v3
n2
C6
o5
v5
n2
C7
o5
v4
n2
C8
o0
o5
v4
n2
o5
v5
n2
C9
o5
v7
n2
C10
o5
v6
n2
C11
o0
o5
v6
n2
o5
v7
n2
C12
o5
v9
n2
C13
o5
v8
n2
C14
o0
o5
v8
n2
o5
v9
n2
C15
o5
v11
n2
C16
o5
v10
n2
C17
o0
o5
v10
n2
o5
v11
n2
C18
o5
v13
n2
C19
o5
v12
n2
C20
o0
o5
v12
n2
o5
v13
n2
C21
o5
v15
n2
C22
o5
v14
n2
C23
o0
o5
v14
n2
o5
v15
n2
C24
o5
v17
n2
C25
o5
v16
n2
C26
o0
o5
v16
n2
o5
v17
n2
C27
o5
v19
n2
C28
o5
v18
n2
C29
o0
o5
v18
n2
o5
v19
n2
C30
o5
v21
n2
C31
o5
v20
n2
C32
o0
o5
v20
n2
o5
v21
n2
C33
o5
v23
n2
C34
o5
v22
n2
C35
o0
o5
v22
n2
o5
v23
n2
C36
o5
v25
n2
C37
o5
v24
n2
C38
o0
o5
v24
n2
o5
v25
n2
C39
o5
v27
n2
C40
o5
v26
n2
C41
o0
o5
v26
n2
o5
v27
n2
C42
o5
v29
n2
C43
o5
v28
n2
C44
o0
o5
v28
n2
o5
v29
n2
O0 0
o54
44
o2
n100
o5
o0
v1
o16
o5
v0
n2
n2
o5
o0
o2
n-1
v0
n1
n2
o2
n100
o5
o0
v3
o16
o5
v2
n2
n2
o5
o0
o2
n-1
v2
n1
n2
o2
n100
o5
o0
v5
o16
o5
v4
n2
n2
o5
o0
o2
n-1
v4
n1
n2
o2
n100
o5
o0
v7
o16
o5
v6
n2
n2
o5
o0
o2
n-1
v6
n1
n2
o2
n100
o5
o0
v9
o16
o5
v8
n2
n2
o5
o0
o2
n-1
v8
n1
n2
o2
n100
o5
o0
v11
o16
o5
v10
n2
n2
o5
o0
o2
n-1
v10
n1
n2
o2
n100
o5
o0
v13
o16
o5
v12
n2
n2
o5
o0
o2
n-1
v12
n1
n2
o2
n100
o5
o0
v15
o16
o5
v14
n2
n2
o5
o0
o2
n-1
v14
n1
n2
o2
n100
o5
o0
v17
o16
o5
v16
n2
n2
o5
o0
o2
n-1
v16
n1
n2
o2
n100
o5
o0
v19
o16
o5
v18
n2
n2
o5
o0
o2
n-1
v18
n1
n2
o2
n100
o5
o0
v21
o16
o5
v20
n2
n2
o5
o0
o2
n-1
v20
n1
n2
o2
n100
o5
o0
v23
o16
o5
v22
n2
n2
o5
o0
o2
n-1
v22
n1
n2
o2
n100
o5
o0
v25
o16
o5
v24
n2
n2
o5
o0
o2
n-1
v24
n1
n2
o2
n100
o5
o0
v27
o16
o5
v26
n2
n2
o5
o0
o2
n-1
v26
n1
n2
o2
n100
o5
o0
v29
o16
o5
v28
n2
n2
o5
o0
o2
n-1
v28
n1
n2
o5
o0
v1
o2
n-1
v2
n2
o5
o0
v3
o2
n-1
v4
n2
o5
o0
v5
o2
n-1
v6
n2
o5
o0
v7
o2
n-1
v8
n2
o5
o0
v9
o2
n-1
v10
n2
o5
o0
v11
o2
n-1
v12
n2
o5
o0
v13
o2
n-1
v14
n2
o5
o0
v15
o2
n-1
v16
n2
o5
o0
v17
o2
n-1
v18
n2
o5
o0
v19
o2
n-1
v20
n2
o5
o0
v21
o2
n-1
v22
n2
o5
o0
v23
o2
n-1
v24
n2
o5
o0
v25
o2
n-1
v26
n2
o5
o0
v27
o2
n-1
v28
n2
x30
0 -2
1 1
2 -2
3 1
4 -2
5 1
6 -2
7 1
8 -2
9 1
10 -2
11 1
12 -2
13 1
14 -2
15 1
16 -2
17 1
18 -2
19 1
20 -2
21 1
22 -2
23 1
24 -2
25 1
26 -2
27 1
28 -2
29 1
r
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
2 0
2 0
2 1
b
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
0 -0.5 0.5
3
k29
3
6
9
12
15
18
21
24
27
30
33
36
39
42
45
48
51
54
57
60
63
66
69
72
75
78
81
84
87
J0 2
0 1
1 0
J1 2
0 0
1 1
J2 2
0 0
1 0
J3 2
2 1
3 0
J4 2
2 0
3 1
J5 2
2 0
3 0
J6 2
4 1
5 0
J7 2
4 0
5 1
J8 2
4 0
5 0
J9 2
6 1
7 0
J10 2
6 0
7 1
J11 2
6 0
7 0
J12 2
8 1
9 0
J13 2
8 0
9 1
J14 2
8 0
9 0
J15 2
10 1
11 0
J16 2
10 0
11 1
J17 2
10 0
11 0
J18 2
12 1
13 0
J19 2
12 0
13 1
J20 2
12 0
13 0
J21 2
14 1
15 0
J22 2
14 0
15 1
J23 2
14 0
15 0
J24 2
16 1
17 0
J25 2
16 0
17 1
J26 2
16 0
17 0
J27 2
18 1
19 0
J28 2
18 0
19 1
J29 2
18 0
19 0
J30 2
20 1
21 0
J31 2
20 0
21 1
J32 2
20 0
21 0
J33 2
22 1
23 0
J34 2
22 0
23 1
J35 2
22 0
23 0
J36 2
24 1
25 0
J37 2
24 0
25 1
J38 2
24 0
25 0
J39 2
26 1
27 0
J40 2
26 0
27 1
J41 2
26 0
27 0
J42 2
28 1
29 0
J43 2
28 0
29 1
J44 2
28 0
29 0
G0 30
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
8 0
9 0
10 0
11 0
12 0
13 0
14 0
15 0
16 0
17 0
18 0
19 0
20 0
21 0
22 0
23 0
24 0
25 0
26 0
27 0
28 0
29 0
