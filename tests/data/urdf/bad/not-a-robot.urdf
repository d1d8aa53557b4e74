<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<sdf version="1.6"><model name="mammal"><link name="trunk"/></model></sdf>
