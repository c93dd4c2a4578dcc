<?xml version="1.0" encoding="UTF-8"?>
<!-- A sign-in form: two text fields bound to data, one a password, and a button that an expression enables once
     both hold something. Enter in either field submits, as the button does. -->
<ui width="420" height="336" background="#161a20">
  <lighting source="default"/>
  <data>
    <value name="form.user" type="text"/>
    <value name="form.password" type="text"/>
  </data>
  <style selector="label" font-size="14" color="#c9ced6"/>
  <style selector="text-field" width="fill" height="40" font-size="17" max-length="64"/>
  <glass-panel id="sign-in" width="fill" height="fill" corner-radius="24" padding="28" tint="#3c4450">
    <column width="fill" spacing="8">
      <label text="Sign in" font-size="24" color="#f2f4f7"/>
      <spacer height="6"/>
      <label text="User name"/>
      <text-field id="user" text="{form.user}" placeholder="you@example.com" on-submit="signIn"/>
      <spacer height="4"/>
      <label text="Password"/>
      <text-field id="password" text="{form.password}" password="true" placeholder="Password" on-submit="signIn"/>
      <spacer height="10"/>
      <row width="fill">
        <spacer width="fill"/>
        <button id="submit" text="Sign in" width="128" height="44" corner-radius="22" material="gold" color="#2e2004"
                enabled="{form.user != '' &amp;&amp; form.password != ''}" on-click="signIn">
          <state name="disabled" opacity="0.4"/>
          <state name="hovered" lift="4"/>
          <transition property="opacity" duration="150ms" easing="ease-out"/>
        </button>
      </row>
    </column>
  </glass-panel>
</ui>
