<ui>
  <style selector=".primry" opacity="0.5"/>
  <button class="primary"/>
</ui>