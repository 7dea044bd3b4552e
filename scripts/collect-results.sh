# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
!# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
C# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
<# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
<# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
<# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
N# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
—# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
{# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
j# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
}# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
k# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
—# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
w# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
'# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
w# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
## shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
0# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
[# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
]# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
{# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
:# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
&# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
2# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
;# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
1# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
;# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
}# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
k# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
[# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
]# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
+# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
2# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
w# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
I# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
F# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
S# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
;# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
[# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
0# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
]# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
[# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
]# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
q# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
k# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
=# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
[# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
j# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
]# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
k# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
{# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
j# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
}# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
j# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
k# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
y# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
k# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
j# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
q# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
x# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
j# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
_# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
;# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
[# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
]# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
&# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
&# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
q# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
^# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
q# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
f# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
2# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
^# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
&# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
2# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
\# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
g# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
2# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
h# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
r# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
:# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
(# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
p# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
*# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
2# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
># shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
v# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
|# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
w# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
-# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
)# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
c# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
,# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
i# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
n# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
 # shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
$# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
o# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
u# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
/# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
t# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
a# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
b# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
l# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
e# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
s# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
.# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
m# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
d# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
"# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null

# shellcheck disable=SC2046 # one argument per cell directory
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
